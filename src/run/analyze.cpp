// run/analyze.cpp — analyze_run: a finished run re-measured from its trajectories (see
// run/analyze.hpp). Every check runs before the output directory is created or locked, so a
// refused analysis writes nothing; every frame passes the checks of system.initial first.
#include "run/analyze.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/config_json.hpp"
#include "io/h5md.hpp"
#include "io/particle_check.hpp"
#include "io/progress.hpp"
#include "io/results_h5.hpp"
#include "io/run_dir_lock.hpp"
#include "measure/sampler.hpp"
#include "run/mixture.hpp"
#include "run/replica.hpp"
#include "run/summary.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;

// Measurement keys the run's summary owns: its temperature carries the target and the time
// average, which the frames alone cannot give.
constexpr const char* kRunOwned[] = {"temperature"};

// Files that mark a run directory; the output directory must not be one.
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
    std::error_code ec;  // a looping link, say: bad input naming the file, not a failure
    const bool there = fs::exists(traj, ec);
    if (ec)
      throw InputError(
          fmt::format("trajectory '{}' cannot be read: {}", traj.string(), ec.message()));
    if (!there) {
      const bool part = fs::exists(fs::path(traj) += ".part", ec);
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

// A truncated or damaged trajectory is bad input (one line), not a failure.
InputError damaged(const fs::path& traj, const std::exception& e) {
  return InputError(fmt::format("trajectory '{}' cannot be read: {}", traj.string(), e.what()));
}

// Opens every trajectory and checks it against the config; returns the readers.
std::vector<H5mdReader> open_readers(const fs::path& dir, const Config& config,
                                     const std::vector<fs::path>& trajs) {
  std::vector<H5mdReader> readers;
  const double L = config.system.box_length;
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
  }
  return readers;
}

}  // namespace

AnalyzeResult analyze_run(const fs::path& dir, const AnalyzeOptions& options) {
  check_overrides(options.overrides);
  check_run_dir(dir);
  AnalyzeResult result;
  result.out_dir = options.out_dir.empty() ? dir / "analysis" : options.out_dir;
  const fs::path& out = result.out_dir;
  check_out_dir(dir, out);
  const Config config = load_config_file((dir / "config.toml").string(), options.overrides);
  const std::vector<fs::path> trajs = trajectories(dir, config);
  const std::vector<H5mdReader> readers = open_readers(dir, config, trajs);
  for (const H5mdReader& r : readers) result.frames += r.frames();
  if (result.frames == 0)
    throw InputError(fmt::format("the trajectories of '{}' hold no frames", dir.string()));

  measure::Sampler sampler(config.measure, config.system.box_length, species_spec(config));
  Progress bar("analyze", double(result.frames), config.output.progress_seconds, options.quiet);
  std::size_t done = 0;
  for (std::size_t t = 0; t < readers.size(); ++t) {
    for (std::size_t k = 0; k < readers[t].frames(); ++k) {
      Snapshot frame;
      try {
        frame = readers[t].read_engine_order(k);  // the run's summation order: its numbers
      } catch (const std::runtime_error& e) {
        throw damaged(trajs[t], e);
      }
      // The checks of system.initial (io/particle_check.hpp), on every frame: a damaged frame
      // is refused, never measured. Frames hold the engine's wrapped positions.
      // A mixture's pairs touch at sigma_ij: each particle's radius from the frame's species.
      std::vector<double> radius;
      if (frame.has_species())
        for (uint8_t sp : frame.species) radius.push_back(0.5 * frame.species_diameter.at(sp));
      if (const auto problem = particle_problem(
              frame.pos, frame.vel, frame.box_length,
              {.wrap = false, .radius = radius.empty() ? nullptr : &radius}, &frame.id))
        throw InputError(
            fmt::format("trajectory '{}' frame {}: {}", trajs[t].string(), k, *problem));
      sampler.add(std::move(frame));
      ++done;
      bar.update(double(done), fmt::format("frame {}/{}", done, result.frames));
    }
  }
  bar.finish();

  nlohmann::json summary =
      merge_summary(read_run_summary(dir / "summary.json"), sampler.summary_json());
  std::vector<std::string> names;
  for (const fs::path& t : trajs) {
    result.trajectories.push_back(fs::absolute(t).lexically_normal());
    names.push_back(result.trajectories.back().string());
  }
  summary["analysis"] = {{"source", fs::absolute(dir).lexically_normal().string()},
                         {"trajectories", names},
                         {"frames", result.frames},
                         {"overrides", options.overrides},
                         {"measure", config_json(config)["measure"]}};
  // One writer per output directory; taken here so that a refused analysis creates nothing.
  const RunDirLock lock(out);  // creates out
  write_results_h5((out / "results.h5").string(), sampler.results(), to_toml(config),
                   run_scalars(summary));
  write_file_atomic(out / "summary.json", summary.dump(2) + "\n");
  return result;
}

}  // namespace grangas
