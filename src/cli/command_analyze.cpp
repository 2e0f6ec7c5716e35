// cli/command_analyze.cpp — `grangas analyze DIR [--set measure.key=value]... [--out OUTDIR]`:
// the command line of run/analyze.hpp's analyze_run (which re-measures a finished run from its
// stored snapshots into OUTDIR, default DIR/analysis), and the two lines it prints.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "run/analyze.hpp"

namespace grangas::cli {

namespace {

struct AnalyzeArgs {
  std::string dir;
  std::string out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;
};

int analyze_command(const AnalyzeArgs& args) {
  AnalyzeOptions options;
  options.out_dir = args.out_dir;
  options.overrides = args.overrides;
  options.quiet = args.quiet;
  const AnalyzeResult r = analyze_run(args.dir, options);  // InputError: exit 2 (main.cpp)
  if (!args.quiet) {
    std::vector<std::string> names;
    for (const auto& t : r.trajectories) names.push_back(t.string());
    std::cout << fmt::format("analyzed {} frames of {}\nwrote {} and {}\n", r.frames,
                             fmt::join(names, ", "), (r.out_dir / "results.h5").string(),
                             (r.out_dir / "summary.json").string());
  }
  return kExitOk;
}

}  // namespace

Command add_analyze_command(CLI::App& parent) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* app = parent.add_subcommand(
      "analyze", "Re-measure a run from its stored snapshots (DIR/trajectory.h5)");
  app->add_option("dir", args->dir, "Run directory written with output.snapshots = true")
      ->required();
  app->add_option("--out,-o", args->out_dir,
                  "Where to write results.h5 and summary.json (default DIR/analysis)");
  app->add_option("--set,-s", args->overrides,
                  "Override one measure.* key, e.g. --set measure.speed_bin=0.05; repeatable, "
                  "applied in order after DIR/config.toml")
      ->type_size(1)
      ->allow_extra_args(false);
  app->add_flag("--quiet,-q", args->quiet, "No progress output");
  return {app, [args] { return analyze_command(*args); }};
}

}  // namespace grangas::cli
