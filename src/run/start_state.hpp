// run/start_state.hpp — the positions and velocities a replica starts from: the paper's fcc
// lattice with Maxwellian velocities (engine/initial_state.hpp), or the frame named by
// system.initial (io/initial_state_file.hpp), bit for bit as stored.
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "io/config.hpp"
#include "run/plan.hpp"

namespace grangas {

struct StartState {
  std::vector<Vec3> pos, vel;  // by particle id
  bool from_file = false;
};

StartState start_state(const Config& config, const RunPlan& plan, uint64_t seed);

}  // namespace grangas
