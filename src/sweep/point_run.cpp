// sweep/point_run.cpp — running one sweep point and reading its outcome (see point_run.hpp).
#include "sweep/point_run.hpp"

#include <fmt/format.h>

#include <fstream>

#include "core/errors.hpp"
#include "core/exit_codes.hpp"
#include "dsmc/run_dsmc.hpp"
#include "io/atomic_file.hpp"
#include "run/run.hpp"
#include "run/stop.hpp"

namespace grangas {

namespace fs = std::filesystem;

int exit_code_of(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e) != nullptr) return kExitInputError;
  if (dynamic_cast<const CollapseError*>(&e) != nullptr) return kExitCollapse;
  return kExitFailure;
}

PointOutcome outcome_of_summary(const nlohmann::json& summary, int exit_code) {
  PointOutcome o;
  o.summary = summary;
  o.status = summary.value("status", std::string("failed"));
  o.exit_code = summary.contains("exit_code") ? summary["exit_code"].get<int>() : exit_code;
  if (o.status == "ok") o.exit_code = kExitOk;
  if (summary.contains("error") && summary["error"].is_string()) o.error = summary["error"];
  // A run's own failure: collapse.
  if (o.status != "ok" && o.exit_code == kExitOk) o.exit_code = kExitCollapse;
  return o;
}

std::optional<PointOutcome> finished_outcome(const fs::path& dir) {
  std::error_code ec;
  const fs::path file = dir / "summary.json";
  if (!fs::exists(file, ec)) return std::nullopt;
  std::ifstream in(file);
  try {
    return outcome_of_summary(nlohmann::json::parse(in), 0);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // written atomically, so this is damage: run the point again
  }
}

PointOutcome record_failure(const fs::path& dir, int exit_code, const std::string& error) {
  PointOutcome o;
  o.status = "failed";
  o.exit_code = exit_code;
  o.error = error;
  o.summary = {{"status", "failed"}, {"error", error}, {"exit_code", exit_code}};
  // A full disk: the point keeps its checkpoints and writes no summary.json, so the next run
  // of the sweep, with room, continues it.
  if (is_no_space_message(error)) return o;
  try {
    std::error_code ec;
    if (fs::is_directory(dir, ec))
      write_file_atomic(dir / "summary.json", o.summary.dump(2) + "\n");
  } catch (const std::exception&) {
    // The table still records it; the point is tried again by the next sweep.
  }
  return o;
}

PointOutcome run_point(const Config& config, const fs::path& dir, int engine_threads,
                       std::function<void(double)> progress) {
  try {
    prepare_run_dir(config, dir);
    RunOptions options;
    options.out_dir = dir.string();
    options.quiet = true;
    options.print_summary = false;
    options.engine_threads = engine_threads;
    if (progress)
      options.progress = [p = std::move(progress)](double done, double total, const std::string&) {
        p(done / total);
      };
    const int code = resume_simulation(options);
    if (stop_signal() != 0 && code >= 128) {
      PointOutcome o;
      o.status = "interrupted";
      o.exit_code = code;
      return o;
    }
    if (auto o = finished_outcome(dir)) return *o;
    return record_failure(dir, 1, "the run wrote no summary.json");
  } catch (const std::exception& e) {
    return record_failure(dir, exit_code_of(e), e.what());
  }
}

PointOutcome run_dsmc_point(const Config& config, const fs::path& dir) {
  try {
    dsmc::DsmcRunOptions options;
    options.out_dir = dir.string();
    options.quiet = true;
    options.print_summary = false;
    const int code = dsmc::run_dsmc(config, options);
    if (auto o = finished_outcome(dir)) return *o;
    return record_failure(dir, code != kExitOk ? code : kExitFailure,
                          "the DSMC run wrote no summary.json");
  } catch (const std::exception& e) {
    return record_failure(dir, exit_code_of(e), e.what());
  }
}

}  // namespace grangas
