// run/cooling_replica.hpp — one replica of a free-cooling run (run/cooling.hpp): from
// system.initial, or from the lattice after run.equilibration collisions per particle of
// elastic dynamics, the inelastic engine sampled at instants geometric in collisions per
// particle. Checkpoints (checkpoint.bin, the ReplicaState of run/replica_state.hpp with the
// samples in protocol_state) every output.checkpoint_seconds at any moment and on a stop;
// writes cooling.json and final.h5 in its directory when done, and with output.snapshots
// trajectory.h5 (one frame per sample). Progress: collisions per particle done of
// run.equilibration (elastic) + run.cooling_collisions.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/engine.hpp"
#include "io/config.hpp"
#include "run/checkpoint.hpp"
#include "run/cooling.hpp"
#include "run/plan.hpp"
#include "run/replica.hpp"

namespace grangas {

// Engine parameters for e at the starting temperature t_start, no forcing.
EngineParams cooling_params(const RunPlan& plan, const Config& c, double t_start, double e);

// Runs the replica from `resume` or from the start. Returns its state: phase Done when
// finished (failure set after a collapse), an earlier phase when stopped (checkpoint written).
ReplicaState run_cooling_replica(const ReplicaJob& job, std::optional<LoadedCheckpoint> resume);

// The samples a replica's state holds.
std::vector<CoolingPoint> cooling_points(const ReplicaState& st, const Config& config);

// cooling.json of one replica (its samples analysed).
std::string cooling_replica_json(const Config& config, const std::vector<CoolingPoint>& pts,
                                 const std::string& failure);

}  // namespace grangas
