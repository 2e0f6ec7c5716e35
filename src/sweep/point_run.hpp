// sweep/point_run.hpp — one sweep point: its state on disk, running it, and what the sweep
// table records about it.
#pragma once
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "io/config.hpp"

namespace grangas {

struct PointOutcome {
  std::string status = "pending";  // pending | ok | failed | interrupted
  int exit_code = 0;
  std::string error;
  nlohmann::json summary;  // summary.json of a finished point (null otherwise)
};

// The outcome of a point whose directory holds a summary.json (ok or failed); nullopt if
// the point has not finished.
std::optional<PointOutcome> finished_outcome(const std::filesystem::path& dir);

// Runs the point in `dir` to the end in this process (replicas on threads), resuming from
// its checkpoints if it was interrupted. Errors become a failed outcome, recorded in
// dir/summary.json when the directory can be written.
// engine_threads: threads of each engine's batch work (0 = as the config says); progress:
// the fraction of the point done, from time to time (may be empty).
PointOutcome run_point(const Config& config, const std::filesystem::path& dir,
                       int engine_threads = 0, std::function<void(double)> progress = {});

// Runs a point of method dsmc in `dir` with the DSMC solver (src/dsmc/run_dsmc, the files of
// `grangas dsmc`). It has no checkpoints: an unfinished one starts again. Errors become a
// failed outcome, as for run_point.
PointOutcome run_dsmc_point(const Config& config, const std::filesystem::path& dir);

// The outcome after the point's summary.json was written with this exit code.
PointOutcome outcome_of_summary(const nlohmann::json& summary, int exit_code);
// Records a point that failed before it could write its own summary (dir/summary.json with
// status "failed", the error and the exit code; best effort) and returns its outcome. A full
// disk (io/atomic_file's no_space_message) writes nothing: the point is retried by a rerun.
PointOutcome record_failure(const std::filesystem::path& dir, int exit_code,
                            const std::string& error);
// Exit code for an exception escaping a point: 2 bad input, 3 collapse, 1 otherwise.
int exit_code_of(const std::exception& e);

}  // namespace grangas
