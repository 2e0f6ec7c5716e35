// dsmc/plan.cpp — the DSMC run plan (time unit, F, steps); see plan.hpp for the choices.
#include "dsmc/plan.hpp"

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "io/protocol.hpp"
#include "theory/enskog.hpp"
#include "theory/hcs.hpp"
#include "theory/sonine_a3.hpp"
#include "theory/sonine_theory.hpp"

namespace grangas::dsmc {

const char* kernel_name(Kernel k) {
  return k == Kernel::HardSpheres ? "hard_spheres" : "maxwell";
}

namespace {
std::vector<double> species_temperatures(const DsmcPlan& p, double t) {
  std::vector<double> ts;
  for (double g : p.ratio_theory) ts.push_back(g * t);
  return ts;
}
}  // namespace

double plan_collision_frequency(const DsmcPlan& p, double t) {
  if (!p.mixture.empty()) {
    const theory::MixtureState m = p.mixture_state();
    const std::vector<double> nu = theory::collision_frequencies(m, species_temperatures(p, t));
    const size_t k = m.species.size();
    double f = 0;
    for (size_t s = 0; s < k; ++s)
      for (size_t u = 0; u < k; ++u) f += m.species[s].fraction * nu[s * k + u];
    return f;
  }
  return theory::collision_frequency(p.volume_fraction, t, p.a2_theory);
}

double plan_cooling_rate(const DsmcPlan& p, double t) {
  if (!p.mixture.empty()) {
    const theory::MixtureState m = p.mixture_state();
    const std::vector<double> z = theory::cooling_rates(m, species_temperatures(p, t));
    double c = 0;
    for (size_t s = 0; s < z.size(); ++s) c += m.species[s].fraction * z[s] * p.ratio_theory[s];
    return c;
  }
  if (p.kernel == Kernel::Maxwell)
    return theory::maxwell_cooling_rate(p.restitution, plan_collision_frequency(p, t));
  return theory::cooling_rate(p.restitution, p.volume_fraction, t, p.a2_theory);
}

DsmcPlan make_dsmc_plan(const Config& c) {
  return make_dsmc_plan(c, mixture_of(c));
}

namespace {

// Time unit and steps from the collision frequency at the plan's T.
void finish_plan(DsmcPlan& p, const Config& c) {
  p.collision_time = 1.0 / plan_collision_frequency(p, p.temperature);
  p.time_step = c.dsmc.time_step * p.collision_time;
  p.equilibration_steps = uint64_t(std::ceil(c.run.equilibration / c.dsmc.time_step - 1e-9));
  p.steps_per_set = uint64_t(std::ceil(c.run.data_set_interval / c.dsmc.time_step - 1e-9));
  p.data_set_interval = double(p.steps_per_set) * p.time_step;
}

// The plan's time unit, F and T of a mixture (plan.hpp).
void plan_mixture(DsmcPlan& p, const Config& c, const DsmcMixture& mx) {
  if (p.kernel != Kernel::HardSpheres)
    throw InputError("dsmc.kernel = \"maxwell\" takes one species only (use \"hard_spheres\")");
  uint64_t total = 0;
  for (uint32_t n : mx.counts) total += n;
  if (mx.counts.size() != mx.species.size() || total != p.n)
    throw InputError("dsmc: the species counts must sum to system.n_particles");
  p.mixture = mx;
  const theory::MixtureState m = p.mixture_state();
  theory::check_mixture(m);
  bool elastic = true;
  for (double e : m.restitution) elastic = elastic && e == 1;
  const bool cooling = protocol_of(c) == Protocol::Cooling;
  p.number_density = 0;
  for (double n : theory::number_densities(m)) p.number_density += n;
  p.chi = 0;        // per pair (BMCSL), in the summary's theory block
  p.a2_theory = 0;  // the Maxwellian approximation
  p.forced = c.forcing.kind == "white_noise";
  p.temperature = c.forcing.temperature;
  p.ratio_theory = (p.forced && !elastic && !cooling) ? theory::heated_temperature_ratios(m)
                                                      : theory::cooling_temperature_ratios(m);
  if (p.forced && elastic) {
    p.forced = false;
    p.strength = 0;
    p.note = "elastic gas: no dissipation to balance, so the white-noise forcing is off (F = 0)";
  } else if (p.forced && c.forcing.strength) {
    p.strength = *c.forcing.strength;
    p.temperature = theory::heated_temperature(m, p.strength);
  } else if (p.forced) {
    p.strength = theory::heated_strength(m, p.temperature);
  }
}

}  // namespace

DsmcPlan make_dsmc_plan(const Config& c, const DsmcMixture& mixture) {
  DsmcPlan p;
  p.kernel = c.dsmc.kernel == "maxwell" ? Kernel::Maxwell : Kernel::HardSpheres;
  p.n = uint32_t(c.system.n_particles);
  p.volume_fraction = c.system.volume_fraction;
  p.box_length = c.system.box_length;
  p.restitution = c.system.restitution;
  p.number_density = theory::number_density(p.volume_fraction);
  p.chi = theory::chi(p.volume_fraction);
  const double e = p.restitution;
  if (!mixture.empty()) {
    plan_mixture(p, c, mixture);
    finish_plan(p, c);
    return p;
  }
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
  finish_plan(p, c);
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
  if (!plan.mixture.empty()) s.mixture = solver_mixture(plan.mixture_state(), s.rate_prefactor);
  return s;
}

}  // namespace grangas::dsmc
