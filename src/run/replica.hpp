// run/replica.hpp — one replica of a run: equilibrate, measure its share of the data sets,
// checkpoint at boundaries, stop cleanly on a signal. A run of R replicas pools their data
// sets afterwards (run/pool.hpp).
//
// Seeds (docs/sweep.md): with R = 1 the replica uses run.seed itself; with R > 1 replica k
// uses the first 63 bits of the Philox stream (run.seed, ReplicaSeed, step k): counter-based,
// so replica k's seed does not depend on R or on which rank runs it.
// Data sets: replica k of R measures M / R data sets, plus one if k < M mod R.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "engine/engine.hpp"
#include "io/config.hpp"
#include "run/checkpoint.hpp"
#include "run/plan.hpp"
#include "run/replica_state.hpp"

namespace grangas {

uint64_t replica_seed(uint64_t run_seed, uint32_t replica, uint32_t replicas);
uint32_t replica_data_sets(uint32_t data_sets, uint32_t replica, uint32_t replicas);
// Time of data set k (0-based) of a replica whose measurement starts at t_start: k + 1 data-set
// intervals on, plus a uniform shift of up to one kick interval (off the kick phase).
double data_set_time(const RunPlan& plan, uint64_t seed, double t_start, uint64_t k);
// Where replica k keeps its checkpoints and log: the run directory itself when R = 1,
// else DIR/replica-k.
std::filesystem::path replica_dir(const std::filesystem::path& run_dir, uint32_t replica,
                                  uint32_t replicas);

struct ReplicaJob {
  const Config& config;  // the run's resolved configuration
  const RunPlan& plan;
  uint32_t replica = 0;
  std::filesystem::path dir;  // replica_dir(...)
  std::function<void(const std::string&)> log;
  // Fraction of this replica's work done (equilibration counts as one data set), and a
  // short status ("T = 1.0031").
  std::function<void(double, const std::string&)> progress;
  unsigned engine_threads = 1;  // threads of the engine's batch work (results do not depend on it)
};

// The engine parameters of a replica whose seed is `seed` (engine_params of the plan with the
// replica's kick seed) on `threads` batch threads (0: all cores; results do not depend on it).
EngineParams replica_engine_params(const RunPlan& plan, const Config& config, uint64_t seed,
                                   unsigned threads);
// A fresh replica's engine at t = 0 from start_state (the lattice or system.initial): what
// run_replica starts from, and grangas.Simulation too.
Engine fresh_replica_engine(const EngineParams& ep, const Config& config, const RunPlan& plan,
                            uint64_t seed);

// Runs the replica from `resume` (a loaded checkpoint) or from the start, checkpointing
// every output.checkpoint_seconds and at the end. Returns the last state: phase Done when
// finished (failure set after a collapse), an earlier phase when a stop was requested (the
// checkpoint of that state is on disk). Other errors propagate.
ReplicaState run_replica(const ReplicaJob& job, std::optional<LoadedCheckpoint> resume);

}  // namespace grangas
