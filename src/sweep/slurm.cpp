// sweep/slurm.cpp — the Slurm array script of a sweep (see slurm.hpp and docs/sweep.md).
#include "sweep/slurm.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "io/atomic_file.hpp"
#include "run/run.hpp"
#include "sweep/sweep.hpp"

namespace grangas {

namespace fs = std::filesystem;

std::string write_slurm_sweep(const SweepSpec& spec, const std::string& out_dir,
                              const std::string& exe) {
  open_sweep_dir(spec, out_dir);
  const fs::path dir = fs::absolute(out_dir);
  std::string list, dsmc;
  for (const SweepPoint& pt : spec.points) {
    prepare_run_dir(pt.config, dir / pt.name);
    list += pt.name + "\n";
    if (pt.method == Method::dsmc) dsmc += (dsmc.empty() ? "" : "|") + pt.name;
  }
  // Names hold only letters, digits and ._+-,= (sweep_spec.cpp), so they are literal patterns.
  const std::string method = dsmc.empty() ? "METHOD=run\n"
                                          : fmt::format(
                                                "case \"$POINT\" in\n  {}) METHOD=dsmc ;;\n"
                                                "  *) METHOD=run ;;\nesac\n",
                                                dsmc);
  write_file_atomic(dir / "points.txt", list);
  const std::string script = fmt::format(
      R"(#!/bin/bash
# Slurm array for the grangas sweep in {dir} ({n} points); written by grangas sweep --slurm.
# Submit: sbatch {dir}/sweep.slurm   (add --time, --partition, ... as your site wants)
# Afterwards, 'grangas sweep {dir}/sweep.toml --out {dir}' collects the table (and runs any
# point that did not finish). A task stopped by the time limit (SIGTERM, see --signal below)
# checkpoints; a requeued task resumes it.
#SBATCH --job-name=grangas-sweep
#SBATCH --array=0-{last}
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
#SBATCH --signal=B:TERM@120
#SBATCH --requeue
#SBATCH --output={dir}/slurm-%A_%a.out
set -u
DIR='{dir}'
GRANGAS='{exe}'
POINT=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" "$DIR/points.txt")
P="$DIR/$POINT"
if grep -qs '"status": "ok"' "$P/summary.json"; then echo "$POINT: already finished"; exit 0; fi
{method}if [ $METHOD = dsmc ]; then
  # The DSMC has no checkpoints: a task stopped before its end (or failed) starts again.
  rm -f "$P/run.log" "$P/results.h5" "$P/summary.json"
  "$GRANGAS" dsmc "$P/config.toml" --out "$P" --quiet &
elif [ -e "$P/run.log" ] || [ -e "$P/summary.json" ] || [ -e "$P/checkpoint.bin" ] ||
     [ -e "$P/checkpoint.prev.bin" ]; then
  "$GRANGAS" run --resume "$P" --quiet &
else
  "$GRANGAS" run "$P/config.toml" --out "$P" --quiet &
fi
# Run in the background and wait, so that the batch shell passes SIGTERM on at once.
PID=$!
trap 'kill -TERM $PID' TERM INT
wait $PID; CODE=$?
if [ $CODE -ge 128 ]; then wait $PID; CODE=$?; fi
exit $CODE
)",
      fmt::arg("dir", dir.string()), fmt::arg("n", spec.points.size()),
      fmt::arg("last", spec.points.size() - 1), fmt::arg("exe", exe), fmt::arg("method", method));
  write_file_atomic(dir / "sweep.slurm", script);
  return (dir / "sweep.slurm").string();
}

}  // namespace grangas
