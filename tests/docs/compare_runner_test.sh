#!/usr/bin/env bash
# bench/compare/compare_codes.py end to end on a small box, with stand-ins for the other codes
# (fake_codes/: their input files and progress lines, not their physics): every code gets its
# row, EDMD is left out of an inelastic run, and the rates come from the stamped lines.
# Usage: compare_runner_test.sh PYTHON SOURCE_DIR
set -euo pipefail
python=$1 src=$2
fake=$src/tests/docs/fake_codes
out=$("$python" "$src/bench/compare/compare_codes.py" --cells 4 --rounds 2 --edmd "$fake/md" \
      --dynamod "$fake/dynamod" --dynarun "$fake/dynarun")
echo "$out"
for code in grangas EDMD DynamO; do
  grep -Eq "^\| $code \| [0-9,]+ \([0-9,]+–[0-9,]+\) \| [0-9,]+ \| 2 \|$" <<<"$out" \
    || { echo "FAIL: no median row of 2 runs for $code"; exit 1; }
done
# EDMD's collisions in t = 1..5: 2 N per unit of time, N = 256.
grep -Eq "EDMD .*\(2,048 collisions, t = 1\.\.5," <<<"$out" || { echo "FAIL: EDMD count"; exit 1; }
# DynamO's: 60 % of the events from t = 1 to the end (100k events per 0.5 time units).
grep -Eq "DynamO .*\(480,000 collisions, t = 1\.\.5," <<<"$out" || { echo "FAIL: DynamO count"; exit 1; }
out=$("$python" "$src/bench/compare/compare_codes.py" --cells 4 --rounds 1 --restitution 0.5 \
      --edmd "$fake/md" --dynamod "$fake/dynamod" --dynarun "$fake/dynarun")
echo "$out"
grep -q "EDMD: cannot run this workload (elastic only)" <<<"$out" || { echo "FAIL: EDMD kept"; exit 1; }
echo "compare runner: OK"
