#include "run/plan.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.hpp"
#include "io/config_species.hpp"
#include "run/mixture.hpp"
#include "run/plan_checks.hpp"
#include "theory/enskog.hpp"
#include "theory/sonine_theory.hpp"

namespace grangas {

namespace {

// A mixture's tau and F from theory/mixture (Maxwellian approximation, BMCSL chi_st): the
// species at T_s = gamma_s T with gamma_s of the steady balance (heated), of the homogeneous
// cooling state, or 1 (elastic); tau = 1 / sum_s x_s sum_t nu_st, and F of the balance.
// Refining F during equilibration (T proportional to F^(2/3) as for one species, since every
// rate scales as sqrt(T)) corrects what the approximation misses.
void mixture_plan(const Config& c, RunPlan& p) {
  const theory::MixtureState m = mixture_state(c);
  const bool dissipates = dissipative(c);
  if (p.forced && c.forcing.strength) {
    p.strength = *c.forcing.strength;
    if (dissipates && p.strength > 0) p.temperature = theory::heated_temperature(m, p.strength);
  } else if (p.forced) {
    p.strength = dissipates ? theory::heated_strength(m, p.temperature) : 0.0;
    p.refine = c.forcing.refine && dissipates;
  }
  const size_t k = m.species.size();
  p.temperature_ratios.assign(k, 1.0);
  if (dissipates && p.forced && p.strength > 0)
    p.temperature_ratios = theory::heated_temperature_ratios(m);
  else if (dissipates && !p.forced)
    p.temperature_ratios = theory::cooling_temperature_ratios(m);
  std::vector<double> ts(k);
  for (size_t s = 0; s < k; ++s) ts[s] = p.temperature_ratios[s] * p.temperature;
  const std::vector<double> nu = theory::collision_frequencies(m, ts);
  double rate = 0;
  for (size_t s = 0; s < k; ++s)
    for (size_t t = 0; t < k; ++t) rate += m.species[s].fraction * nu[s * k + t];
  p.collision_time = 1.0 / rate;
}

}  // namespace

RunPlan make_plan(const Config& c) {
  check_config_numbers(c);  // run/plan_checks.hpp: what the engine can compute at all
  RunPlan p;
  p.n = uint32_t(c.system.n_particles);
  p.box_length = c.system.box_length;
  p.volume_fraction = c.system.volume_fraction;
  p.restitution = c.system.restitution;
  const double e = p.restitution, nu = p.volume_fraction;
  p.a2_hs = theory::a2_hs(3, e);
  p.forced = c.forcing.kind == "white_noise";
  p.temperature = c.forcing.temperature;
  const bool mixture = !unit_species(c);
  if (mixture) {
    p.a2_hs = 0;  // the Maxwellian approximation of theory/mixture
    mixture_plan(c, p);
  } else if (p.forced && c.forcing.strength) {
    p.strength = *c.forcing.strength;
    if (e < 1 && p.strength > 0)
      p.temperature = theory::temperature_from_strength(e, nu, p.strength, p.a2_hs);
  } else if (p.forced) {
    // Enskog energy balance 2F = zeta(T) T with the first Sonine correction (Eq. 12).
    p.strength = theory::noise_strength(e, nu, p.temperature, p.a2_hs);
    p.refine = c.forcing.refine && e < 1;
  }
  if (p.forced && p.strength == 0) {
    p.forced = false;
    p.note =
        !dissipative(c)
            ? "elastic gas: no dissipation to balance, so the white-noise forcing is off (F = 0)"
            : "forcing.strength = 0: no forcing";
  }
  if (!mixture) p.collision_time = theory::mean_collision_time(nu, p.temperature, p.a2_hs);
  p.kicked = uint32_t(c.forcing.kicked);
  p.mean_kick_interval = c.forcing.kick_interval * p.collision_time;
  p.kick_interval = p.mean_kick_interval * p.kicked / p.n;
  p.equilibration_time = c.run.equilibration * p.collision_time;
  p.data_set_interval = c.run.data_set_interval * p.collision_time;
  check_plan_numbers(p);
  return p;
}

EngineParams engine_params(const RunPlan& plan, const Config& c) {
  EngineParams e;
  e.box_length = plan.box_length;
  e.restitution = plan.restitution;
  e.guard_speed = c.engine.collapse_guard * std::sqrt(plan.temperature);
  e.speed_unit = std::sqrt(plan.temperature);
  if (c.engine.collapse_model == "tc") e.tc_time = c.engine.tc_time * plan.collision_time;
  // 2^20 collisions normally span ~2^21 tau / N (N/2 per tau), more than 2^20 tau / (5 N); a
  // millionth of that is collapse. Kicks do not count (engine.cpp).
  e.collapse_window = 1e-6 * 1048576.0 * plan.collision_time / (5.0 * plan.n);
  // Keep the arrays in spatial order between global kicks' re-sorts (engine.hpp): with forcing
  // every 2 mean collision times (T is held steady); without, every N collisions (what 2 tau
  // holds at a steady T), however fast the gas cools.
  if (plan.forced)
    e.reorder_interval = 2.0 * plan.collision_time;
  else
    e.reorder_collisions = uint64_t(plan.n);
  if (plan.forced)
    e.forcing = WhiteNoiseParams{plan.strength, plan.kick_interval, plan.kicked, c.run.seed};
  e.mixture = engine_mixture(c);  // empty without [[species]]
  return e;
}

}  // namespace grangas
