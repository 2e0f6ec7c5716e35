// run/replica_state.hpp — everything one replica of a run is, between two data sets: what a
// checkpoint holds (run/checkpoint.hpp) and what the pooling step (run/pool.hpp) reads.
//
// The engine part may be taken at any moment (a checkpoint every output.checkpoint_seconds of
// wall time, a stop): engine_state is then the engine's whole unsynchronised state
// (Engine::save_state), from which it continues bit for bit; pos/vel are the particles brought
// to `time`, by id, which the meaning checks read (run/checkpoint_checks.hpp).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "engine/engine.hpp"
#include "measure/sampler_state.hpp"
#include "run/equilibrate.hpp"
#include "run/thermo.hpp"

namespace grangas {

enum class ReplicaPhase : uint32_t { Equilibrating = 0, Measuring = 1, Done = 2 };

struct ReplicaState {
  std::string config_toml;  // the run's resolved configuration (to_toml)
  uint32_t replica = 0, replicas = 1;
  uint64_t seed = 0;       // this replica's seed (replica_seed)
  uint32_t data_sets = 0;  // data sets this replica measures (replica_data_sets)
  ReplicaPhase phase = ReplicaPhase::Equilibrating;
  EquilibrationState eq;
  // The measurement starts at t_start with the counters `start` (summary differences).
  double t_start = 0;
  EngineStats start;
  // Engine at the boundary.
  double time = 0;
  uint64_t kick_step = 0;
  double strength = 0;  // F in use
  EngineStats stats;
  std::vector<Vec3> pos, vel;  // by particle id, at `time`
  std::string engine_state;    // Engine::save_state(); empty in version-1 checkpoints
  // A data set under way (its interval interrupted) and the counters at its start.
  bool in_set = false;
  EngineStats set_start;
  // Measured so far.
  std::vector<Thermo> sets;
  measure::SamplerState sampler;
  // Outcome and bookkeeping.
  std::string failure;  // non-empty: stopped early (collapse), with exit_code
  int32_t exit_code = 0;
  double wall_seconds = 0;  // wall time spent on this replica over all sessions
  uint64_t sequence = 0;    // checkpoints written before this one
  // What a protocol other than the steady one keeps (free cooling: its samples so far,
  // run/cooling_state.hpp), in that protocol's own encoding; empty for steady runs.
  std::string protocol_state;
};

}  // namespace grangas
