// run/start_state.cpp — lattice + Maxwellian, or system.initial (see start_state.hpp).
#include "run/start_state.hpp"

#include <algorithm>

#include "engine/initial_state.hpp"
#include "io/initial_state_file.hpp"
#include "run/mixture.hpp"

namespace grangas {

StartState start_state(const Config& config, const RunPlan& plan, uint64_t seed) {
  StartState s;
  if (!config.system.initial.empty()) {
    InitialState f = read_initial_state(config.system.initial, run_species(config));
    s.pos = std::move(f.pos);
    s.vel = std::move(f.vel);
    s.species = std::move(f.species);
    s.from_file = true;
    return s;
  }
  if (config.species.empty()) {
    s.pos = lattice_positions(plan.n, plan.box_length);
    s.vel = maxwellian_velocities(plan.n, plan.temperature, seed);
    return s;
  }
  s.species = species_of_ids(config, seed);
  double sigma_max = 0;
  std::vector<double> mass(plan.n);
  for (const SpeciesConfig& sp : config.species) sigma_max = std::max(sigma_max, sp.diameter);
  for (uint32_t i = 0; i < plan.n; ++i) mass[i] = config.species[s.species[i]].mass;
  s.pos = lattice_positions(plan.n, plan.box_length, sigma_max);
  s.vel = maxwellian_velocities(plan.n, plan.temperature, seed, mass);
  return s;
}

std::vector<uint8_t> start_species(const Config& config, uint64_t seed) {
  if (config.species.empty()) return {};
  if (!config.system.initial.empty())
    return read_initial_state(config.system.initial, run_species(config)).species;
  return species_of_ids(config, seed);
}

}  // namespace grangas
