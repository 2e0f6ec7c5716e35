// run/start_state.hpp — the positions and velocities a replica starts from: the paper's fcc
// lattice with Maxwellian velocities (engine/initial_state.hpp), or the frame named by
// system.initial (io/initial_state_file.hpp), bit for bit as stored.
#pragma once
#include <cstdint>
#include <vector>
#include <cstdint>

#include "core/vec3.hpp"
#include "io/config.hpp"
#include "run/plan.hpp"

namespace grangas {

struct StartState {
  std::vector<Vec3> pos, vel;  // by particle id
  std::vector<uint8_t> species;  // by particle id; empty without [[species]]
  bool from_file = false;
};

// A mixture's lattice start: the lattice spaced for the largest sphere, the species dealt over
// the ids by `seed` (run/mixture.hpp), Maxwellian velocities with sum m v = 0 and every species
// at the plan's T.
StartState start_state(const Config& config, const RunPlan& plan, uint64_t seed);

// Only the species by id of that start (the file is read again for system.initial).
std::vector<uint8_t> start_species(const Config& config, uint64_t seed);

}  // namespace grangas
