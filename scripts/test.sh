#!/usr/bin/env bash
# The README's test command: install, build, fuzz the file readers briefly, run the engine tests
# under ASan + UBSan (scripts/asan.sh ci-more: the engine, io and run tests), then every test except
# those labelled `long`.
# A skipped test fails the run unless .ci/allowed-skips names it with a reason outside the
# project's control (scripts/check-skips.py, whose count line is the last thing printed); before
# it, the slowest 20 tests with their wall times (scripts/slowest-tests.py).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# A short fuzz run of the file readers (config, sweep, checkpoint); clang comes from the setup,
# so a skip here is a failure too.
GRANGAS_FUZZ_REQUIRED=1 bash scripts/fuzz.sh 15
bash scripts/asan.sh ci-more
cd build
rc=0
ctest -LE long --output-on-failure -j "$(nproc)" --timeout 600 \
  --output-junit "$PWD/ctest-junit.xml" || rc=$?
# Per-test wall times stay in the log: the 20 slowest of both runs (a test grown slow shows).
python3 ../scripts/slowest-tests.py --top 20 ../build-asan/ctest-junit.xml ctest-junit.xml || rc=1
python3 ../scripts/check-skips.py ../.ci/allowed-skips ../build-asan/ctest-junit.xml \
  ctest-junit.xml || rc=1
exit "$rc"
