// dsmc/plan.cpp — the DSMC run plan (time unit, F, steps); see plan.hpp for the choices.
#include "dsmc/plan.hpp"

#include <cmath>
#include <numbers>

#include "io/protocol.hpp"
#include "theory/enskog.hpp"
#include "theory/hcs.hpp"
#include "theory/sonine_a3.hpp"
#include "theory/sonine_theory.hpp"

namespace grangas::dsmc {

const char* kernel_name(Kernel k) {
  return k == Kernel::HardSpheres ? "hard_spheres" : "maxwell";
}

double plan_collision_frequency(const DsmcPlan& p, double t) {
  return theory::collision_frequency(p.volume_fraction, t, p.a2_theory);
}

double plan_cooling_rate(const DsmcPlan& p, double t) {
  if (p.kernel == Kernel::Maxwell)
    return theory::maxwell_cooling_rate(p.restitution, plan_collision_frequency(p, t));
  return theory::cooling_rate(p.restitution, p.volume_fraction, t, p.a2_theory);
}

DsmcPlan make_dsmc_plan(const Config& c) {
  DsmcPlan p;
  p.kernel = c.dsmc.kernel == "maxwell" ? Kernel::Maxwell : Kernel::HardSpheres;
  p.n = uint32_t(c.system.n_particles);
  p.volume_fraction = c.system.volume_fraction;
  p.box_length = c.system.box_length;
  p.restitution = c.system.restitution;
  p.number_density = theory::number_density(p.volume_fraction);
  p.chi = theory::chi(p.volume_fraction);
  const double e = p.restitution;
  // Maxwell: omega and zeta have no a2 factor (the rate does not see the relative speed).
  // Free cooling (run.protocol = "cooling") uses the HCS a2 (theory/hcs.hpp).
  const bool cooling = protocol_of(c) == Protocol::Cooling;
  p.a2_theory = p.kernel != Kernel::HardSpheres ? 0.0
                : cooling                       ? theory::a2_hcs(3, e)
                                                : theory::a2_hs(3, e);
  p.forced = c.forcing.kind == "white_noise";
  p.temperature = c.forcing.temperature;
  if (p.forced && c.forcing.strength) {
    p.strength = *c.forcing.strength;
    // zeta ~ sqrt(T): 2F = zeta(1) T^{3/2}, so T = (2F / zeta(1))^{2/3}.
    if (e < 1 && p.strength > 0)
      p.temperature = std::cbrt(std::pow(2.0 * p.strength / plan_cooling_rate(p, 1.0), 2.0));
  } else if (p.forced) {
    p.strength = 0.5 * plan_cooling_rate(p, p.temperature) * p.temperature;  // 2F = zeta T
  }
  if (p.forced && p.strength == 0) {
    p.forced = false;
    p.note = "elastic gas: no dissipation to balance, so the white-noise forcing is off (F = 0)";
  }
  p.collision_time = 1.0 / plan_collision_frequency(p, p.temperature);
  p.time_step = c.dsmc.time_step * p.collision_time;
  p.equilibration_steps = uint64_t(std::ceil(c.run.equilibration / c.dsmc.time_step - 1e-9));
  p.steps_per_set = uint64_t(std::ceil(c.run.data_set_interval / c.dsmc.time_step - 1e-9));
  p.data_set_interval = double(p.steps_per_set) * p.time_step;
  return p;
}

SolverParams solver_params(const DsmcPlan& plan, const Config& c) {
  SolverParams s;
  s.kernel = plan.kernel;
  s.restitution = plan.restitution;
  s.rate_prefactor = plan.number_density * plan.chi * std::numbers::pi;
  s.strength = plan.forced ? plan.strength : 0.0;
  s.dt = plan.time_step;
  s.group_size = uint32_t(std::min<int64_t>(c.dsmc.group_size, int64_t(plan.n)));
  s.seed = c.run.seed;
  s.threads = c.dsmc.threads;
  return s;
}

}  // namespace grangas::dsmc
