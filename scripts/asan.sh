#!/usr/bin/env bash
# Builds grangas with AddressSanitizer + UndefinedBehaviorSanitizer (the CMake preset `asan`,
# into ./build-asan) and runs tests under it; any ASan/UBSan report fails its test.
#   bash scripts/asan.sh          # the whole ctest suite except `long` (DEVELOPERS.md)
#   bash scripts/asan.sh ci       # the engine tests only (~2.5 CPU-min)
#   bash scripts/asan.sh ci-more  # CI's part (scripts/test.sh): the engine, io and run tests
#                                 # (~11 CPU-min cold, DEVELOPERS.md)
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
    # The engine (event queue, cells, threads: the memory-heaviest code) and its tests only.
    cmake --build build-asan -j "$(nproc)" --target tests_engine
    LABEL='^engine$'
    ;;
  ci-more)
    # What tests/engine, tests/io and tests/run run (ctest labels engine, io, run; the targets
    # tests_<folder> of tests/CMakeLists.txt).
    cmake --build build-asan -j "$(nproc)" --target tests_engine tests_io tests_run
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
