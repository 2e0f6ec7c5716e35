// cli/command_sweep.cpp — `grangas sweep SWEEP.toml --out DIR [-j K] [--slurm]`: a grid of runs,
// each in its own directory, with a sweep table; under mpirun the points are shared out
// over the ranks. Every point's configuration is checked before anything is written.
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "core/errors.hpp"
#include "run/stop.hpp"
#include "sweep/mpi_transport.hpp"
#include "sweep/slurm.hpp"
#include "sweep/sweep.hpp"

namespace grangas::cli {

namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string sweep_path;
  std::string out_dir;
  bool slurm = false;
  bool quiet = false;
  int jobs = 1;
};

int sweep_command(const SweepArgs& args) {
  SweepSpec spec;
  try {
    spec = load_sweep_file(args.sweep_path);
    check_sweep_dir(spec, args.out_dir);
  } catch (const InputError&) {
    if (launcher_rank() != 0) return kExitInputError;  // rank 0 says it once
    throw;
  }
  if (args.slurm) {
    if (launcher_world_size() > 1 && launcher_rank() != 0) return kExitOk;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const std::string script =
        write_slurm_sweep(spec, args.out_dir, ec ? std::string("grangas") : exe.string());
    fmt::print("wrote {} ({} points); submit it with: sbatch {}\n", script, spec.points.size(),
               script);
    return kExitOk;
  }
  install_stop_handlers();
  SweepOptions options;
  options.out_dir = args.out_dir;
  options.quiet = args.quiet;
  options.jobs = args.jobs;
  return run_sweep(spec, options);
}

}  // namespace

Command add_sweep_command(CLI::App& parent) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* app = parent.add_subcommand(
      "sweep", "Run a grid of configurations, one run directory per point, with a sweep table");
  app->add_option("sweep", args->sweep_path,
                  "Sweep file: [base.*] tables and a [grid] (docs/sweep.md)")
      ->required();
  app->add_option("--out,-o", args->out_dir,
                  "Sweep directory; an existing one holding the same sweep is continued")
      ->required();
  app->add_flag("--slurm", args->slurm,
                "Write the point configs and a Slurm array script (one task per point) instead "
                "of running");
  app->add_option("--jobs,-j", args->jobs,
                  "Points run at once in this process, sharing the cores (default 1; ignored "
                  "under mpirun, where every rank takes points)")
      ->check(CLI::Range(1, 256));
  app->add_flag("--quiet,-q", args->quiet, "No line per finished point");
  return {app, [args] { return sweep_command(*args); }};
}

}  // namespace grangas::cli
