// run/plan.hpp — from a resolved Config to the numbers the engine needs: time unit (the
// Enskog mean collision time), noise strength F (Eq. 3), kick interval, collapse guard.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "engine/engine.hpp"
#include "io/config.hpp"

namespace grangas {

struct RunPlan {
  uint32_t n = 0;
  double box_length = 0, volume_fraction = 0, restitution = 1;
  double temperature = 1;      // target (or, with an explicit F, the Enskog steady T)
  double strength = 0;         // F of Eq. 3; 0 = no forcing
  bool forced = false;
  bool refine = false;         // refine F during equilibration (target T given, F not)
  double a2_hs = 0;            // van Noije & Ernst a2 (Eq. 12, corrected), used in F and tau
  double collision_time = 1;   // tau = 1 / omega_E(T) (Enskog, with the a2 factor)
  double mean_kick_interval = 0;  // dtbar (time units)
  double kick_interval = 0;    // dt between kick events = dtbar N_k / N
  uint32_t kicked = 0;         // N_k
  double equilibration_time = 0, data_set_interval = 0;
  std::string note;            // e.g. why forcing was switched off
  // A mixture ([[species]] other than unit spheres with one e): the theory's T_s / T of the
  // plan's protocol (theory/mixture.hpp: heated balance, free cooling, or 1 when elastic),
  // from which tau and F are computed. Empty otherwise.
  std::vector<double> temperature_ratios;
};

RunPlan make_plan(const Config& c);
EngineParams engine_params(const RunPlan& plan, const Config& c);

}  // namespace grangas
