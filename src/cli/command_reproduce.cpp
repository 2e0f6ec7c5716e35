// cli/command_reproduce.cpp — `grangas reproduce [--quick | --full] [--out DIR] [-j K]`: the
// paper's state points are a sweep (examples/paper/quick.toml or full.toml, listed MD and DSMC
// points, docs/sweep.md), run by `grangas sweep`'s own driver — resuming, -j K points at once,
// MPI ranks under mpirun — and then drawn into DIR/figures with report.html by grangas_plots.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/python_package.hpp"
#include "core/errors.hpp"
#include "core/exit_codes.hpp"
#include "run/stop.hpp"
#include "sweep/mpi_transport.hpp"
#include "sweep/sweep.hpp"

namespace grangas::cli {

namespace {

namespace fs = std::filesystem;

struct ReproduceArgs {
  bool quick = false;
  bool full = false;
  std::string out_dir;
  std::string sweep_path;
  int jobs = 2;
  bool dry_run = false;
  bool no_figures = false;
  bool quiet = false;
};

int reproduce_command(const ReproduceArgs& a) {
  const std::string set = a.full ? "full" : "quick";
  const std::string path = a.sweep_path.empty()
                               ? (python::examples_root() / "paper" / (set + ".toml")).string()
                               : a.sweep_path;
  const std::string name = a.sweep_path.empty() ? set : fs::path(path).stem().string();
  const std::string out = a.out_dir.empty() ? "grangas-out/reproduce-" + set : a.out_dir;
  SweepSpec spec;
  try {
    spec = load_sweep_file(path);
    check_sweep_dir(spec, out);
  } catch (const InputError&) {
    if (launcher_rank() != 0) return kExitInputError;  // rank 0 says it once
    throw;
  }
  const bool rank0 = launcher_rank() == 0;
  if (rank0) {
    size_t done = 0;
    for (const SweepPoint& p : spec.points)
      done += finished_outcome(fs::path(out) / p.name) ? 1 : 0;
    fmt::print(
        "grangas reproduce ({}): {} points into {}: {} done earlier, {} to run, {} at a "
        "time\n",
        name, spec.points.size(), out, done, spec.points.size() - done, a.jobs);
    if (a.dry_run) {
      for (const SweepPoint& p : spec.points)
        if (!finished_outcome(fs::path(out) / p.name))
          fmt::print("  would run {} ({})\n", p.name, p.method == Method::dsmc ? "dsmc" : "md");
    }
    std::fflush(stdout);
  }
  if (a.dry_run) return kExitOk;
  install_stop_handlers();
  SweepOptions options;
  options.out_dir = out;
  options.quiet = a.quiet;
  options.jobs = a.jobs;
  const int code = run_sweep(spec, options);
  if (!rank0 || a.no_figures || code >= kExitSignalBase) return code;
  const fs::path figures = fs::path(out) / "figures";
  const int drawn = python::run_module({"figures", out, "--out", figures.string(), "--title",
                                        fmt::format("grangas reproduce ({})", name)});
  if (drawn == kExitOk) fmt::print("report: {}\n", (figures / "report.html").string());
  return drawn == kExitOk ? code : drawn;
}

}  // namespace

Command add_reproduce_command(CLI::App& parent) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* app = parent.add_subcommand(
      "reproduce",
      "Run the paper's state points (a sweep, resuming) and draw its figures and a "
      "report");
  CLI::Option* quick = app->add_flag(
      "--quick", args->quick, "The reduced set, N = 8000, 20 data sets (default; about 5 minutes)");
  CLI::Option* full = app->add_flag("--full", args->full,
                                    "The paper's runs, N up to 477,500, 50 data sets (many hours)");
  quick->excludes(full);
  app->add_option("--out,-o", args->out_dir,
                  "Sweep directory (default ./grangas-out/reproduce-quick or -full); one holding "
                  "the same sweep is continued");
  app->add_option("--sweep", args->sweep_path,
                  "Run this sweep file instead (like examples/paper/quick.toml, docs/sweep.md)");
  app->add_option("--jobs,-j", args->jobs,
                  "Points run at once, sharing the cores (default 2; ignored under mpirun)")
      ->check(CLI::Range(1, 256));
  app->add_flag("--dry-run", args->dry_run, "List the points still to run and exit");
  app->add_flag("--no-figures", args->no_figures, "Only run, do not draw");
  app->add_flag("--quiet,-q", args->quiet, "No line per finished point");
  return {app, [args] { return reproduce_command(*args); }};
}

}  // namespace grangas::cli
