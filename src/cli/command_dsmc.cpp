// cli/command_dsmc.cpp — `grangas dsmc [CONFIG.toml] --out DIR [--set table.key=value]...`:
// Direct Simulation Monte Carlo of the homogeneous Enskog-Boltzmann equation with white-noise
// heating (paper Eq. 5-7), same config keys and outputs as `grangas run` (docs/dsmc.md).
//
// As for `run`, the whole configuration is checked before anything is written, and a directory
// that already holds a run is refused (one holding only the config being run is accepted).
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
#include "dsmc/run_dsmc.hpp"
#include "io/config.hpp"

namespace grangas::cli {

namespace {

struct DsmcArgs {
  std::string config_path;
  std::string out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;
  bool dry_run = false;
};

int dsmc_command(const DsmcArgs& args) {
  const Config config = load_config(args.config_path, args.overrides);
  if (args.dry_run) {
    fmt::print("{}", to_toml(config));
    return kExitOk;
  }
  dsmc::DsmcRunOptions options;
  options.out_dir = args.out_dir.empty() ? default_out_dir("dsmc-") : args.out_dir;
  options.quiet = args.quiet;
  // A directory prepared for this config alone (a sweep's Slurm task) is a fresh run, as for run.
  if (!is_prepared_dir(options.out_dir, args.config_path)) check_out_dir(options.out_dir, false);
  return dsmc::run_dsmc(config, options);
}

}  // namespace

Command add_dsmc_command(CLI::App& parent) {
  auto args = std::make_shared<DsmcArgs>();
  CLI::App* app = parent.add_subcommand(
      "dsmc", "Direct Simulation Monte Carlo of the Enskog-Boltzmann equation (no positions)");
  app->add_option("config", args->config_path,
                  "TOML configuration (docs/config.md; [dsmc] table in docs/dsmc.md); none = "
                  "the built-in defaults");
  app->add_option("--out,-o", args->out_dir,
                  "Run directory (default ./grangas-out/dsmc-<YYYYmmdd-HHMMSS>); must not hold a "
                  "run");
  app->add_option("--set,-s", args->overrides,
                  "Override one key, e.g. --set dsmc.kernel=maxwell or "
                  "--set system.restitution=0.9; repeatable, applied in order")
      ->type_size(1)
      ->allow_extra_args(false);
  app->add_flag("--quiet,-q", args->quiet, "No progress output");
  app->add_flag("--dry-run", args->dry_run,
                "Check the configuration, print it fully resolved and exit without running");
  return {app, [args] { return dsmc_command(*args); }};
}

}  // namespace grangas::cli
