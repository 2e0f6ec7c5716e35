#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang and runs each for SECONDS (default 15):
#   bash scripts/fuzz.sh [SECONDS]        # CI: a short run after ctest
#   bash scripts/fuzz.sh 3600             # a long run (docs/restart.md)
# Without clang it skips, unless GRANGAS_FUZZ_REQUIRED=1 (CI, scripts/test.sh): then it fails.
# Crashes, leaks, timeouts (> 10 s per input) and allocations above 512 MB fail the run;
# the input that failed is left in build-fuzz/ as crash-* / timeout-* / oom-*.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET="${1:-15}"
CXX_FUZZ="$(command -v clang++-14 || command -v clang++ || true)"
skip() {
  echo "fuzz: skipped ($1)"
  [ "${GRANGAS_FUZZ_REQUIRED:-0}" = 1 ] && { echo "fuzz: a skip is a failure here"; exit 1; }
  exit 0
}
[ -n "$CXX_FUZZ" ] || skip "clang++ not found; scripts/install-deps.sh installs clang-14"
if ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' |
    "$CXX_FUZZ" -x c++ -fsanitize=fuzzer - -o /tmp/grangas-fuzz-probe 2>/dev/null; then
  skip "$CXX_FUZZ cannot link -fsanitize=fuzzer; install libclang-rt-14-dev"
fi
rm -f /tmp/grangas-fuzz-probe
cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER="$CXX_FUZZ" >/dev/null
cmake --build build-fuzz -j "$(nproc)"

# Seed corpora: the checked-in files, plus a small checkpoint written by the grangas binary
# when it has been built.
mkdir -p build-fuzz/corpus
for t in config sweep checkpoint; do
  mkdir -p "build-fuzz/corpus/$t"
  cp -n fuzz/corpus/$t/* "build-fuzz/corpus/$t/" 2>/dev/null || true
done
if [ -x build/src/cli/grangas ] && [ ! -e build-fuzz/corpus/checkpoint/run.bin ]; then
  tmp="$(mktemp -d)"
  build/src/cli/grangas run --quiet --out "$tmp/run" --set system.n_particles=24 \
    --set run.data_sets=2 --set run.data_set_interval=5 --set run.equilibration=1 \
    --set measure.correlations=false --set measure.speed_bin=0.5 >/dev/null 2>&1 || true
  [ -e "$tmp/run/checkpoint.bin" ] && cp "$tmp/run/checkpoint.bin" build-fuzz/corpus/checkpoint/run.bin
  # A cooling run's checkpoint: its samples in the protocol state (format version 4).
  build/src/cli/grangas run --quiet --out "$tmp/cool" --set system.n_particles=24 \
    --set forcing.kind=none --set run.protocol=cooling --set system.restitution=0.6 \
    --set run.equilibration=1 --set run.cooling_collisions=2 --set run.cooling_samples=4 \
    >/dev/null 2>&1 || true
  [ -e "$tmp/cool/checkpoint.bin" ] && cp "$tmp/cool/checkpoint.bin" build-fuzz/corpus/checkpoint/cooling.bin
  rm -rf "$tmp"
fi

for t in config sweep checkpoint; do
  echo "fuzz: fuzz_$t for ${SECONDS_PER_TARGET} s"
  # The config target gets the schema's keys and values as a dictionary (fuzz/config.dict).
  dict=""
  [ -e "fuzz/$t.dict" ] && dict="-dict=../fuzz/$t.dict"
  (cd build-fuzz && ./fuzz_$t "corpus/$t" $dict -max_total_time="$SECONDS_PER_TARGET" -timeout=10 \
      -malloc_limit_mb=512 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
      2>"fuzz_$t.log") || { tail -40 "build-fuzz/fuzz_$t.log"; exit 1; }
  grep -E "stat::number_of_executed_units" "build-fuzz/fuzz_$t.log" || true
done
echo "fuzz: no crash, hang or unbounded allocation"
