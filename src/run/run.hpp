// run/run.hpp — one simulation run: config -> replicas (engine -> samplers) -> pooled outputs.
//
// A run directory holds config.toml, run.log, the checkpoints (checkpoint.bin and
// checkpoint.prev.bin; with run.replicas = R > 1 in replica-k/ for each replica), and at the
// end summary.json and results.h5. See docs/restart.md.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "run/pool.hpp"
#include "run/replica_state.hpp"

namespace grangas {

struct RunOptions {
  std::string out_dir;        // run directory; created if missing
  bool quiet = false;         // no progress output
  bool print_summary = true;  // print the key numbers at the end
  int threads = 0;            // replicas run at once; 0 = min(R, hardware threads)
  // threads of each engine's batch work; 0 = engine.threads of the config (whose 0 means the
  // cores divided among the replicas run at once). Results do not depend on it.
  int engine_threads = 0;
  // Called (from the replicas' threads, one call at a time) with the work done of the total
  // (one unit per replica) and a status such as "T = 1.002" at every stage and data set; may
  // be empty. The Python front end forwards it to its callback or bar (src/python/run.cpp).
  std::function<void(double done, double total, const std::string& status)> progress;
};

// Runs the simulation described by `config` from the start and writes config.toml,
// run.log, checkpoints, summary.json and results.h5 into options.out_dir.
// Returns the process exit code: 0, 3 (collapse), or 128 + signal when SIGINT / SIGTERM
// stopped it at a boundary (a checkpoint is then on disk; resume_simulation continues).
// Throws InputError on bad input.
int run_simulation(const Config& config, const RunOptions& options);

// Continues the run in options.out_dir from its newest intact checkpoints (the configuration
// comes from out_dir/config.toml; replicas without a checkpoint start from the beginning,
// finished ones are not run again). The result is bit for bit that of the uninterrupted run,
// apart from the wall-clock fields. InputError if the directory holds no run or its
// checkpoints are all corrupt or belong to another configuration.
int resume_simulation(const RunOptions& options);

// `--resume DIR --set ...`: resume_simulation with DIR/config.toml changed by the overrides,
// which may only raise run.data_sets (or change the [output] intervals): a finished run measures
// the added data sets, and the result equals bit for bit the run that asked for that many from
// the start (run/extend.hpp). InputError naming any other key. config.toml is rewritten only
// after every check passed.
int extend_simulation(const RunOptions& options, const std::vector<std::string>& overrides);

// --- building blocks for schedulers that spread replicas over processes (sweep, MPI) ---

// DIR/config.toml, parsed (InputError if missing or bad).
Config load_run_config(const std::filesystem::path& dir);
// Creates DIR and writes config.toml (atomically) if it is not there yet.
void prepare_run_dir(const Config& config, const std::filesystem::path& dir);
// Runs (or resumes, or skips when finished) replica k of the run in DIR. Log lines go to
// DIR/run.log (and stderr unless quiet).
ReplicaState run_replica_in(const Config& config, const std::filesystem::path& dir,
                            uint32_t replica, bool quiet);
// Appends `line` to DIR/run.log (never through a link), as the run's own lines are.
void append_run_log(const std::filesystem::path& dir, const std::string& line);
// Pools the finished replicas of DIR (from their final checkpoints) into summary.json and
// results.h5.
PoolOutcome finish_run(const Config& config, const std::filesystem::path& dir, bool quiet);

}  // namespace grangas
