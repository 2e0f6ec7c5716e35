// cli/command_analyze.cpp — `grangas analyze DIR [--set measure.key=value]... [--out OUTDIR]`.
//
// Re-measures a finished run from its stored snapshots: reads DIR/config.toml and
// DIR/trajectory.h5 (written with output.snapshots = true; with run.replicas = R > 1 the
// replicas' DIR/replica-k/trajectory.h5, pooled in replica order as the run pools them), applies
// the --set overrides (only [measure] keys: anything else would describe another simulation), feeds
// every frame to a measure::Sampler and writes results.h5 and summary.json into OUTDIR (default
// DIR/analysis), both atomically. The summary keeps the run's own fields (temperature, collision
// frequency, pressure, events, theory, ...) from DIR/summary.json and replaces the measurement keys
// (sonine, sonine_recursion, sonine_histogram, a1_check, tail, correlation, data_sets); an
// "analysis" object records the source and the overrides. DIR's own files are never written.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/config_json.hpp"
#include "io/h5md.hpp"
#include "io/progress.hpp"
#include "io/results_h5.hpp"
#include "io/run_dir_lock.hpp"
#include "measure/sampler.hpp"
#include "run/replica.hpp"
#include "run/summary.hpp"

namespace grangas::cli {

namespace {

namespace fs = std::filesystem;

struct AnalyzeArgs {
  std::string dir;
  std::string out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;
};

// Measurement keys the run's summary owns: its temperature carries the target and the time
// average, which the frames alone cannot give.
constexpr const char* kRunOwned[] = {"temperature"};

// Files that mark a run directory; OUTDIR must not be one.
constexpr const char* kRunMarkers[] = {"config.toml", "run.log"};

void check_overrides(const std::vector<std::string>& overrides) {
  for (const std::string& item : overrides) {
    const std::string key = item.substr(0, item.find('='));
    if (key.rfind("measure.", 0) != 0 || key.size() == 8) {
      throw InputError(fmt::format(
          "analyze --set accepts only measure.* keys, not '{}' (the stored snapshots fix the "
          "simulation; change it with 'grangas run')",
          key));
    }
  }
}

void check_run_dir(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw InputError(fmt::format("'{}' is not a directory", dir.string()));
  if (!fs::exists(dir / "config.toml"))
    throw InputError(fmt::format("'{}' holds no config.toml (not a run directory)", dir.string()));
}

// The trajectory of each replica, in pooling order.
std::vector<fs::path> trajectories(const fs::path& dir, const Config& config) {
  std::vector<fs::path> out;
  const auto r = uint32_t(config.run.replicas);
  for (uint32_t k = 0; k < r; ++k) {
    const fs::path traj = replica_dir(dir, k, r) / "trajectory.h5";
    if (!fs::exists(traj)) {
      const bool part = fs::exists(fs::path(traj) += ".part");
      throw InputError(fmt::format(
          "'{}' holds no {} (run with output.snapshots = true{})", dir.string(),
          fs::relative(traj, dir).string(),
          part ? "; the .part beside it is an unfinished run's trajectory: rename it to "
                 "analyze the frames it holds"
               : ""));
    }
    out.push_back(traj);
  }
  return out;
}

void check_out_dir(const fs::path& dir, const fs::path& out) {
  std::error_code ec;
  if (fs::exists(out) && !fs::is_directory(out))
    throw InputError(fmt::format("--out '{}' exists and is not a directory", out.string()));
  if (fs::weakly_canonical(out, ec) == fs::weakly_canonical(dir, ec))
    throw InputError(fmt::format(
        "--out '{}' is the run directory itself; analyze never overwrites a run's results",
        out.string()));
  for (const char* name : kRunMarkers) {
    if (fs::exists(out / name))
      throw InputError(fmt::format("--out '{}' holds a run ({} exists); choose another directory",
                                   out.string(), name));
  }
}

nlohmann::json read_run_summary(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json::object();  // a run that stopped before its summary
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    return j.is_object() ? j : nlohmann::json::object();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("'{}' is not valid JSON: {}", path.string(), e.what()));
  }
}

// The run's summary with the measurement keys replaced by the new ones.
nlohmann::json merge_summary(nlohmann::json run, const nlohmann::json& measured) {
  for (const auto& [key, value] : measured.items()) {
    bool keep = false;
    for (const char* owned : kRunOwned) keep = keep || (key == owned && run.contains(key));
    if (!keep) run[key] = value;
  }
  return run;
}

int analyze_command(const AnalyzeArgs& args) {
  check_overrides(args.overrides);
  const fs::path dir = args.dir;
  check_run_dir(dir);
  const fs::path out = args.out_dir.empty() ? dir / "analysis" : fs::path(args.out_dir);
  check_out_dir(dir, out);
  const Config config = load_config_file((dir / "config.toml").string(), args.overrides);
  const std::vector<fs::path> trajs = trajectories(dir, config);

  std::vector<H5mdReader> readers;
  std::size_t frames = 0;
  const double L = config.system.box_length;
  // A truncated or damaged trajectory is bad input (exit 2, one line), not a failure.
  auto damaged = [](const fs::path& traj, const std::exception& e) {
    return InputError(fmt::format("trajectory '{}' cannot be read: {}", traj.string(), e.what()));
  };
  for (const fs::path& traj : trajs) {
    try {
      readers.emplace_back(traj);
    } catch (const std::runtime_error& e) {
      throw damaged(traj, e);
    }
    const H5mdReader& r = readers.back();
    if (r.n_particles() != std::size_t(config.system.n_particles) ||
        (r.frames() > 0 && std::abs(r.box_length() - L) > 1e-9 * L)) {
      throw InputError(fmt::format("'{}' (N = {}, L = {}) does not match '{}' (N = {}, L = {})",
                                   traj.string(), r.n_particles(), r.box_length(),
                                   (dir / "config.toml").string(), config.system.n_particles, L));
    }
    frames += r.frames();
  }
  if (frames == 0)
    throw InputError(fmt::format("the trajectories of '{}' hold no frames", args.dir));

  measure::Sampler sampler(config.measure, L);
  Progress bar("analyze", double(frames), config.output.progress_seconds, args.quiet);
  std::size_t done = 0;
  for (std::size_t t = 0; t < readers.size(); ++t) {
    const H5mdReader& r = readers[t];
    for (std::size_t k = 0; k < r.frames(); ++k) {
      try {
        sampler.add(r.read_engine_order(k));  // the run's summation order: its numbers exactly
      } catch (const std::runtime_error& e) {
        throw damaged(trajs[t], e);
      }
      ++done;
      bar.update(double(done), fmt::format("frame {}/{}", done, frames));
    }
  }
  bar.finish();

  nlohmann::json summary =
      merge_summary(read_run_summary(dir / "summary.json"), sampler.summary_json());
  std::vector<std::string> trajectory_names;
  for (const fs::path& t : trajs)
    trajectory_names.push_back(fs::absolute(t).lexically_normal().string());
  summary["analysis"] = {{"source", fs::absolute(dir).lexically_normal().string()},
                         {"trajectories", trajectory_names},
                         {"frames", frames},
                         {"overrides", args.overrides},
                         {"measure", config_json(config)["measure"]}};
  // One writer per output directory; taken here so that a refused analyze creates nothing.
  const RunDirLock lock(out);  // creates out
  const std::string config_text = to_toml(config);
  write_results_h5((out / "results.h5").string(), sampler.results(), config_text,
                   run_scalars(summary));
  write_file_atomic(out / "summary.json", summary.dump(2) + "\n");
  if (!args.quiet) {
    std::cout << fmt::format("analyzed {} frames of {}\nwrote {} and {}\n", frames,
                             fmt::join(trajectory_names, ", "), (out / "results.h5").string(),
                             (out / "summary.json").string());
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
