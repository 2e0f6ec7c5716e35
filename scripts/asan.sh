#!/usr/bin/env bash
# Builds grangas with AddressSanitizer + UndefinedBehaviorSanitizer (the CMake preset `asan`,
# into ./build-asan) and runs tests under it; any ASan/UBSan report fails its test.
#   bash scripts/asan.sh          # the whole ctest suite except `long` (DEVELOPERS.md)
#   bash scripts/asan.sh ci       # CI's part (scripts/test.sh): the engine tests
#   bash scripts/asan.sh ci-more  # the engine, io and run tests (~10 min on 2 cores)
# The ctest JUnit result is build-asan/ctest-junit.xml (scripts/check-skips.py reads it).
set -euo pipefail
cd "$(dirname "$0")/.."
SCOPE="${1:-all}"
cmake --preset asan >/dev/null
# UBSan reports with a stack (the build already aborts on the first one: -fno-sanitize-recover).
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
JUNIT="$PWD/build-asan/ctest-junit.xml"
rm -f "$JUNIT"
case "$SCOPE" in
  ci)
    # The engine (event queue, cells, threads: the memory-heaviest code) and its tests only:
    # 19 objects, ~2.5 min on 2 idle cores without ccache, inside CI's budget.
    cmake --build build-asan -j "$(nproc)" --target test_engine
    LABEL='^engine$'
    ;;
  ci-more)
    # The executables of tests/engine, tests/io and tests/run (ctest labels engine, io, run).
    cmake --build build-asan -j "$(nproc)" --target test_engine test_io test_run test_cooling \
      test_extend test_sampling_phase test_collapse_model
    LABEL='^(engine|io|run)$'
    ;;
  all)
    cmake --build build-asan -j "$(nproc)"
    LABEL='.'
    ;;
  *) echo "usage: bash scripts/asan.sh [all|ci|ci-more]" >&2; exit 2 ;;
esac
cd build-asan
ctest -L "$LABEL" -LE long --output-on-failure -j "$(nproc)" --timeout 1200 --output-junit "$JUNIT"
