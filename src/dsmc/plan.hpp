// dsmc/plan.hpp — from a resolved Config to the numbers of a DSMC run: kernel, Enskog time unit
// (the mean collision time tau), noise strength F (Eq. 3), time step, steps per data set.
//
// Units as in the MD (sigma = m = k_B = 1). The volume fraction nu enters only through the
// number density n = 6 nu / pi and the contact value chi(nu) in the collision rate
// n chi pi sigma^2 |g| (Enskog's homogeneous collision operator): they fix the time scale and
// nothing else, so f(c) and the a_k do not depend on nu.
//   * hard spheres: tau = 1/omega_E(T) and F = zeta(T) T / 2 with the first-Sonine a2 (Eq. 12
//     corrected), exactly as the MD run plan (run/plan.cpp);
//   * pseudo-Maxwell molecules: the collision frequency is the hard-sphere Maxwellian one,
//     omega = 4 n chi sqrt(pi T), for every f; the cooling rate is exactly (1 - e^2) omega / 4
//     (theory::maxwell_cooling_rate), so F = zeta T / 2 is the exact steady strength.
// The run starts from a Maxwellian at the target T with this F and lets T settle (no F
// refinement): the settled T differs from the target only by the error of the theory's zeta.
//
// Mixtures (hard spheres): tau = 1 / sum_s x_s sum_t nu_st and F = heated_strength(T) of the
// Maxwellian-approximation theory (theory/mixture.hpp) at the species temperatures gamma_s T
// of the heated state (forced) or of the homogeneous cooling state (cooling protocol); the
// start is a Maxwellian at one T for every species (engine/initial_state.hpp).
#pragma once
#include <cstdint>
#include <string>

#include "dsmc/mixture.hpp"
#include "dsmc/solver.hpp"
#include "io/config.hpp"

namespace grangas::dsmc {

struct DsmcPlan {
  Kernel kernel = Kernel::HardSpheres;
  uint32_t n = 0;
  double volume_fraction = 0, restitution = 1, box_length = 0;
  double number_density = 0, chi = 1;
  double temperature = 1;  // target (or the steady T of an explicit F)
  double strength = 0;     // F of Eq. 3; 0 = no forcing
  bool forced = false;
  double a2_theory = 0;       // a2 used in tau and F (hard spheres: Eq. 12 corrected; Maxwell: 0)
  double collision_time = 1;  // tau = 1 / omega at the target T
  double time_step = 0;       // dt (time units)
  uint64_t equilibration_steps = 0, steps_per_set = 0;
  double data_set_interval = 0;  // steps_per_set x dt (time units)
  std::string note;
  DsmcMixture mixture;               // empty: the one-species gas
  std::vector<double> ratio_theory;  // gamma_s = T_s / T of the theory (mixtures)
  theory::MixtureState mixture_state() const {
    return dsmc::mixture_state(mixture, volume_fraction);
  }
};

const char* kernel_name(Kernel k);
// The configuration's own mixture ([[species]], dsmc/mixture.hpp mixture_of), if any.
DsmcPlan make_dsmc_plan(const Config& c);
// The same for a mixture (an empty one: the plan above). Throws InputError for what the DSMC
// cannot run (the Maxwell kernel with species; a mixture theory cannot describe).
DsmcPlan make_dsmc_plan(const Config& c, const DsmcMixture& mixture);
SolverParams solver_params(const DsmcPlan& plan, const Config& c);

// Collision frequency per particle and cooling rate of the plan's kernel at temperature t, with
// the first-Sonine a2 factors for hard spheres (theory/enskog.hpp) and exact for Maxwell; for a
// mixture sum_s x_s sum_t nu_st and sum_s x_s zeta_s gamma_s at T_s = gamma_s t.
double plan_collision_frequency(const DsmcPlan& plan, double t);
double plan_cooling_rate(const DsmcPlan& plan, double t);

}  // namespace grangas::dsmc
