#include "run/plan.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.hpp"
#include "theory/enskog.hpp"
#include "theory/sonine_theory.hpp"

namespace grangas {

namespace {

// Limits of what can be simulated at all (issue 13), refused before anything is written.
void check_simulable(const Config& c) {
  // Kicks: a kick event re-predicts its N_k particles (all N for global kicks, N_k > N/2), and
  // there are N / (kick_interval N_k) of them per tau, against N re-predictions per tau for the
  // N/2 collisions: the kicks cost 1/kick_interval (to 2/kick_interval) times the collisions.
  // Below 1e-4 that is > 10^4 times the work of the physics: no run ends.
  constexpr double kMinKickInterval = 1e-4, kMaxKickInterval = 0.2;
  if (c.forcing.kind == "white_noise" && !(c.forcing.kick_interval >= kMinKickInterval))
    throw InputError(fmt::format(
        "forcing.kick_interval = {} is outside the allowed range [{}, {}]: below {} the kicks "
        "cost over 10^4 times the collisions' work and no run ends",
        c.forcing.kick_interval, kMinKickInterval, kMaxKickInterval, kMinKickInterval));
  // Time: the engine's clock is an absolute double. Its resolution at the run's end, t 2^-52,
  // must stay below 1e-4 of the mean time between events (~tau / N): the run's end,
  // equilibration + data_sets x interval, must be <= 2^52 1e-4 / N mean collision times.
  const double n = double(c.system.n_particles);
  const double t_max = std::ldexp(1e-4, 52) / n;
  const double eq = c.run.equilibration, sets = double(c.run.data_sets);
  const double max_interval = (t_max - eq) / sets;
  if (!(eq + sets * c.run.data_set_interval <= t_max))
    throw InputError(fmt::format(
        "run.data_set_interval = {:.6g} is outside the allowed range [5, {:.6g}] for N = {} and "
        "{} data sets: the double-precision clock would no longer resolve the collisions",
        c.run.data_set_interval, max_interval, c.system.n_particles, c.run.data_sets));
}

}  // namespace

RunPlan make_plan(const Config& c) {
  check_simulable(c);
  RunPlan p;
  p.n = uint32_t(c.system.n_particles);
  p.box_length = c.system.box_length;
  p.volume_fraction = c.system.volume_fraction;
  p.restitution = c.system.restitution;
  const double e = p.restitution, nu = p.volume_fraction;
  p.a2_hs = theory::a2_hs(3, e);
  p.forced = c.forcing.kind == "white_noise";
  p.temperature = c.forcing.temperature;
  if (p.forced && c.forcing.strength) {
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
    p.note = "elastic gas: no dissipation to balance, so the white-noise forcing is off (F = 0)";
  }
  p.collision_time = theory::mean_collision_time(nu, p.temperature, p.a2_hs);
  p.kicked = uint32_t(c.forcing.kicked);
  p.mean_kick_interval = c.forcing.kick_interval * p.collision_time;
  p.kick_interval = p.mean_kick_interval * p.kicked / p.n;
  p.equilibration_time = c.run.equilibration * p.collision_time;
  p.data_set_interval = c.run.data_set_interval * p.collision_time;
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
  // Keep the arrays in spatial order when no global kick re-sorts them (engine.hpp).
  e.reorder_interval = 2.0 * plan.collision_time;
  if (plan.forced)
    e.forcing = WhiteNoiseParams{plan.strength, plan.kick_interval, plan.kicked, c.run.seed};
  return e;
}

}  // namespace grangas
