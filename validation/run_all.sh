#!/bin/bash
# The runs behind docs/reproduction/ apart from the full-scale set (assemble_full.sh), niced;
# OUT is scratch space (only the tables made from it are committed, docs/reproduction/README.md).
# Estimated ~25 CPU-minutes; step 1 may run alongside steps 2-4.
#   bash validation/run_all.sh GRANGAS_EXE OUT
set -eu
exe=$1 out=$2 here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
n="nice -n 10"
# 1. Density scan, MD (sweep files beside this script).
$n "$exe" sweep -j 2 "$here/density_scan/sweep_e0.5.toml" --out "$out/scan_e0.5" || true
# 2. The nu -> 0 reference: DSMC at the scan's N and e (a2 of the DSMC does not depend on nu).
for e in 0.5 0.1; do
  m=$([ $e = 0.5 ] && echo 1200 || echo 300)
  $n "$exe" dsmc --out "$out/dsmc_e$e" --quiet --set system.n_particles=2000 \
    --set system.volume_fraction=0.0428246815 --set system.restitution=$e --set run.seed=12 \
    --set run.data_sets=$m --set run.data_set_interval=5 --set run.equilibration=30 \
    --set measure.correlations=false
done
# 3. The TC model at e = 0.1, nu = 21.4 % (docs/collapse.md): standard and tc, same seed.
for model in guard tc; do
  $n "$exe" run --out "$out/tc_$model" --quiet --set system.n_particles=3000 \
    --set system.volume_fraction=0.2141234075 --set system.restitution=0.1 --set run.seed=21 \
    --set run.data_sets=300 --set run.data_set_interval=5 --set run.equilibration=30 \
    --set measure.correlations=false --set engine.collapse_model=$model
done
$n "$exe" sweep -j 1 "$here/density_scan/sweep_e0.1.toml" --out "$out/scan_e0.1" || true
# 4. The paper's state points, quick variant (N = 8000, 20 data sets).
$n "$exe" reproduce --quick -j 1 --out "$out/quick"
