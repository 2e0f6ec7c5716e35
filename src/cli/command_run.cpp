// cli/command_run.cpp — `grangas run [CONFIG.toml] [--out DIR] [--set table.key=value]...`
// and `grangas run --resume DIR`.
//
// The whole configuration is parsed and checked before anything is written, and
// a directory that already holds a run is refused, so bad input damages nothing; --resume is
// the way into such a directory. SIGINT / SIGTERM stop the run at the next data-set boundary
// with a checkpoint (exit 130 / 143). Under mpirun the replicas are shared out over the ranks.
#include <fmt/chrono.h>
#include <fmt/format.h>

#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "run/out_dir.hpp"
#include "core/errors.hpp"
#include "io/config.hpp"
#include "run/memory_estimate.hpp"
#include "run/plan_checks.hpp"
#include "run/run.hpp"
#include "run/stop.hpp"
#include "sweep/mpi_run.hpp"
#include "sweep/mpi_transport.hpp"

namespace grangas::cli {

namespace {

struct RunArgs {
  std::string config_path;
  std::string out_dir;
  std::vector<std::string> overrides;
  std::string resume_dir;
  bool quiet = false;
  bool dry_run = false;
  int threads = 0;
};

// Under mpirun: the run's own validation, as run_dir does (a rank runs one replica at a time);
// rank 0 reports a refusal once, the others return false.
bool validate_on_ranks(const Config& config, int threads) {
  try {
    validate_run(config, run_check_options(config, 1, threads));
  } catch (const InputError&) {
    if (launcher_rank() != 0) return false;
    throw;
  }
  return true;
}

int run_command(const RunArgs& args) {
  if (!args.resume_dir.empty()) {
    if (!args.config_path.empty() || !args.out_dir.empty() || args.dry_run)
      throw InputError(
          "--resume DIR takes the configuration from DIR/config.toml: give no "
          "CONFIG, --out or --dry-run with it (--set run.data_sets=M adds data sets)");
    RunOptions options;
    options.out_dir = args.resume_dir;
    options.quiet = args.quiet;
    options.engine_threads = args.threads;
    const Config config = load_run_config(options.out_dir);  // checks before anything runs
    install_stop_handlers();
    if (!args.overrides.empty()) {
      if (mpi_launched())
        throw InputError("--resume DIR --set: extend the run without mpirun, then resume it there");
      return extend_simulation(options, args.overrides);
    }
    if (mpi_launched()) {
      if (!validate_on_ranks(config, args.threads)) return kExitInputError;
      return run_replicas_mpi(config, options);
    }
    return resume_simulation(options);
  }
  const Config config = load_config(args.config_path, args.overrides);
  if (args.dry_run) {
    // The run's own validation (run/plan_checks.hpp); the memory estimate goes to stderr, so
    // that stdout stays the resolved config.toml.
    const RunCheckOptions check = run_check_options(config, 0, args.threads);
    const RunPlan plan = validate_run(config, check);
    const MemoryEstimate m =
        estimate_memory(config, plan, check.replicas_at_once, check.engine_threads);
    const MachineMemory have = machine_memory();
    fmt::print("{}", to_toml(config));
    fmt::print(stderr,
               "memory: about {} ({} per replica, {} at once: engine {}, FFT grid {}); "
               "this machine has {} ({})\n",
               format_bytes(m.total), format_bytes(m.replica), m.replicas_at_once,
               format_bytes(m.engine), format_bytes(m.fft_grid),
               have.available > 0 ? format_bytes(have.available) : std::string("an unknown amount"),
               have.available > 0 ? have.source : std::string("no /proc/meminfo"));
    return kExitOk;
  }
  RunOptions options;
  options.out_dir = args.out_dir.empty() ? default_out_dir() : args.out_dir;
  options.quiet = args.quiet;
  options.engine_threads = args.threads;
  if (!is_prepared_dir(options.out_dir, args.config_path)) check_out_dir(options.out_dir, true);
  install_stop_handlers();
  if (mpi_launched()) {
    if (!validate_on_ranks(config, args.threads)) return kExitInputError;
    return run_replicas_mpi(config, options);
  }
  return run_simulation(config, options);
}

}  // namespace

Command add_run_command(CLI::App& parent) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* app = parent.add_subcommand("run", "Simulate a heated granular gas and measure it");
  app->add_option("config", args->config_path,
                  "TOML configuration (see docs/config.md); none = the built-in defaults");
  app->add_option("--out,-o", args->out_dir,
                  "Run directory (default ./grangas-out/<YYYYmmdd-HHMMSS>); must not hold a run");
  app->add_option("--set,-s", args->overrides,
                  "Override one key, e.g. --set system.restitution=0.8 or "
                  "--set measure.tail_window=[2.5,4]; the value is read as TOML, a bare word "
                  "as a string; repeatable, applied in order")
      ->type_size(1)
      ->allow_extra_args(false);
  app->add_option("--resume", args->resume_dir,
                  "Continue the run in DIR from its last intact checkpoint (config from "
                  "DIR/config.toml); the result equals the uninterrupted run bit for bit");
  app->add_option("--threads", args->threads,
                  "Threads of each engine's batch work for this process (overrides "
                  "engine.threads, also with --resume; results do not depend on it)")
      ->check(CLI::Range(1, 256));
  app->add_flag("--quiet,-q", args->quiet, "No progress output");
  app->add_flag("--dry-run", args->dry_run,
                "Check the configuration, print it fully resolved and exit without running");
  return {app, [args] { return run_command(*args); }};
}

}  // namespace grangas::cli
