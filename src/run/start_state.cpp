// run/start_state.cpp — lattice + Maxwellian, or system.initial (see start_state.hpp).
#include "run/start_state.hpp"

#include "engine/initial_state.hpp"
#include "io/initial_state_file.hpp"

namespace grangas {

StartState start_state(const Config& config, const RunPlan& plan, uint64_t seed) {
  StartState s;
  if (!config.system.initial.empty()) {
    InitialState f = read_initial_state(config.system.initial);
    s.pos = std::move(f.pos);
    s.vel = std::move(f.vel);
    s.from_file = true;
    return s;
  }
  s.pos = lattice_positions(plan.n, plan.box_length);
  s.vel = maxwellian_velocities(plan.n, plan.temperature, seed);
  return s;
}

}  // namespace grangas
