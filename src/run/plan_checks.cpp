// run/plan_checks.cpp — see plan_checks.hpp. Every refusal is one line naming the key that was
// set and a range that is not empty.
#include "run/plan_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "core/errors.hpp"
#include "io/config_checks.hpp"
#include "io/config_schema.hpp"
#include "io/config_species.hpp"
#include "io/initial_state_file.hpp"
#include "io/protocol.hpp"
#include "run/memory_estimate.hpp"
#include "run/mixture.hpp"
#include "run/plan.hpp"
#include "theory/enskog.hpp"
#include "theory/sonine_theory.hpp"

namespace grangas {

namespace {

std::string g6(double v) {
  return fmt::format("{:.6g}", v);
}

// Kicks: a kick event re-predicts its N_k particles (all N for global kicks, N_k > N/2), and
// there are N / (kick_interval N_k) of them per tau, against N re-predictions per tau for the
// N/2 collisions: the kicks cost 1/kick_interval (to 2/kick_interval) times the collisions.
// Below 1e-4 that is > 10^4 times the work of the physics: no run ends.
void check_kick_interval(const Config& c) {
  constexpr double kMinKickInterval = 1e-4, kMaxKickInterval = 0.2;
  if (c.forcing.kind == "white_noise" && !(c.forcing.kick_interval >= kMinKickInterval))
    throw InputError(fmt::format(
        "forcing.kick_interval = {} is outside the allowed range [{}, {}]: below {} the kicks "
        "cost over 10^4 times the collisions' work and no run ends",
        format_number(c.forcing.kick_interval), format_number(kMinKickInterval),
        format_number(kMaxKickInterval), format_number(kMinKickInterval)));
}

// Cells hold ~0.45 particles (engine.cpp), so their side is w = (0.45 / n)^(1/3) at number
// density n = 6 nu / pi, while the mean free path is 1 / (sqrt 2 pi n chi), chi -> 1 when
// dilute: a particle crosses 0.294 n^(-2/3) cells per collision, each crossing an event as
// costly as a collision. At nu = 1e-7 that is 8.8e3; below it, over 10^4 (as for the kicks
// above; nu = 1e-300 gave 10^199, a run that never ends).
void check_dilution(const Config& c) {
  const double nu = c.system.volume_fraction;
  if (!(nu >= kMinEngineVolumeFraction))
    throw InputError(fmt::format(
        "system.volume_fraction = {}{} is outside the allowed range [{}, {}] of the "
        "event-driven engine: below {} a particle crosses over 10^4 cells per collision and "
        "no run ends",
        format_number(nu), c.system.initial.empty() ? std::string() : " (from system.initial)",
        format_number(kMinEngineVolumeFraction), format_number(kMaxVolumeFraction),
        format_number(kMinEngineVolumeFraction)));
}

// An explicit F sets the steady temperature T = (2F / zeta(1))^(2/3) (Eq. 3, Enskog): F is
// allowed where that T lies inside forcing.temperature's range.
void check_strength(const Config& c) {
  if (c.forcing.kind != "white_noise" || !c.forcing.strength) return;
  const double f = *c.forcing.strength, e = c.system.restitution, nu = c.system.volume_fraction;
  if (f == 0) return;  // no forcing (check_run says whether a run can be steady without)
  double lo = 0, hi = std::pow(config_schema::kMaxTemperature, 1.5);
  std::string why = "the elastic gas has no steady temperature; F ~ T^3/2";
  if (e < 1) {
    const double a2 = theory::a2_hs(3, e);
    lo = theory::noise_strength(e, nu, config_schema::kMinTemperature, a2);
    hi = theory::noise_strength(e, nu, config_schema::kMaxTemperature, a2);
    why = fmt::format(
        "F whose Enskog steady temperature at e = {}, nu = {} lies in "
        "forcing.temperature's range [{}, {}]",
        format_number(e), format_number(nu), format_number(config_schema::kMinTemperature),
        format_number(config_schema::kMaxTemperature));
  }
  if (!(f >= lo && f <= hi))
    throw InputError(fmt::format(
        "forcing.strength = {} is outside the allowed range [{}, {}] ({}); 0 = no forcing",
        format_number(f), g6(lo), g6(hi), why));
}

}  // namespace

// Time: the engine's clock is an absolute double. Its resolution at the run's end, t 2^-52,
// must stay below 1e-4 of the mean time between events (~tau / N): the run's end must be
// <= 2^52 1e-4 / N mean collision times.
double clock_limit(uint64_t n_particles) {
  return std::ldexp(1e-4, 52) / double(std::max<uint64_t>(1, n_particles));
}

namespace {

// equilibration + data_sets x data_set_interval <= clock_limit(N). The message gives each
// key's range with the other two as set (those that are not empty), or, when none is, with
// the other two at their minimum (0, 2, 5): never an empty range, always the key that was set.
void check_clock(const Config& c) {
  const double t_max = clock_limit(uint64_t(c.system.n_particles));
  const double eq = c.run.equilibration, sets = double(c.run.data_sets);
  const double dt = c.run.data_set_interval;
  const double end = eq + sets * dt;
  if (end <= t_max) return;
  constexpr double kMinSets = 2, kMinInterval = 5;
  auto ranges = [&](double eq_, double sets_, double dt_) {
    std::vector<std::string> out;
    if (t_max - sets_ * dt_ >= 0)
      out.push_back(fmt::format("run.equilibration in [0, {}]", g6(t_max - sets_ * dt_)));
    if (std::floor((t_max - eq_) / dt_) >= kMinSets)
      out.push_back(fmt::format("run.data_sets in [2, {}]",
                                fmt::format("{:.0f}", std::floor((t_max - eq_) / dt_))));
    if ((t_max - eq_) / sets_ >= kMinInterval)
      out.push_back(fmt::format("run.data_set_interval in [5, {}]", g6((t_max - eq_) / sets_)));
    return out;
  };
  std::vector<std::string> allowed = ranges(eq, sets, dt);
  std::string with = "with the other two as set";
  if (allowed.empty()) {
    with = "with the other two at their minimum (0, 2, 5)";
    allowed = {fmt::format("run.equilibration in [0, {}]", g6(t_max - kMinSets * kMinInterval)),
               fmt::format("run.data_sets in [2, {:.0f}]", std::floor(t_max / kMinInterval)),
               fmt::format("run.data_set_interval in [5, {}]", g6(t_max / kMinSets))};
  }
  std::string list;
  for (const std::string& s : allowed) list += (list.empty() ? "" : ", or ") + s;
  throw InputError(fmt::format(
      "run.equilibration + run.data_sets x run.data_set_interval = {} + {} x {} = {} mean "
      "collision times is above the {} that the double-precision clock resolves for N = {} "
      "(2^52 x 1e-4 / N); allowed {}: {}",
      format_number(eq), c.run.data_sets, format_number(dt), g6(end), g6(t_max),
      c.system.n_particles, with, list));
}

}  // namespace

void check_config_numbers(const Config& c) {
  check_dilution(c);
  check_kick_interval(c);
  check_strength(c);
  check_clock(c);
}

void check_plan_numbers(const RunPlan& p) {
  // Backstop: with the ranges above, every number of the plan is a normal double; one that is
  // not would make the engine compute with zeros or infinities (and loop), so it is refused.
  auto normal = [&](const char* what, double v, bool zero_ok) {
    if (std::isnormal(v) && v > 0) return;
    if (zero_ok && v == 0) return;
    throw InputError(fmt::format(
        "the run's {} = {} is not a positive normal number (system.volume_fraction = {}, "
        "system.restitution = {}, forcing.temperature = {}): change those keys",
        what, format_number(v), format_number(p.volume_fraction), format_number(p.restitution),
        format_number(p.temperature)));
  };
  normal("temperature", p.temperature, false);
  normal("mean collision time", p.collision_time, false);
  normal("equilibration time", p.equilibration_time, true);
  normal("data-set interval", p.data_set_interval, false);
  if (p.forced) {
    normal("noise strength F", p.strength, false);
    normal("mean kick interval", p.mean_kick_interval, false);
    normal("kick interval", p.kick_interval, false);
  }
}

namespace {

// The steady protocol measures a stationary state: something must balance the collisions'
// dissipation (forcing at e < 1), and nothing may heat a gas that cannot dissipate (e = 1).
void check_steady(const Config& c, const RunPlan& p) {
  if (protocol_of(c) != Protocol::Steady) return;
  // A mixture dissipates when some pair of species has e_st < 1.
  const bool dissipates = dissipative(c);
  const std::string e = c.species.empty() ? fmt::format("system.restitution = {}",
                                                        format_number(c.system.restitution))
                                          : std::string("the [[species]] pairs' restitutions");
  if (dissipates && c.forcing.kind == "none")
    throw InputError(fmt::format(
        "forcing.kind = \"none\" with {} < 1 and run.protocol = "
        "\"steady\": nothing balances the dissipation, the gas cools and no steady state "
        "exists; use run.protocol = \"cooling\", forcing.kind = \"white_noise\" or "
        "system.restitution = 1",
        e));
  if (dissipates && !p.forced)
    throw InputError(fmt::format(
        "forcing.strength = 0 with {} < 1 and run.protocol = \"steady\": "
        "nothing balances the dissipation and no steady state exists; give forcing.strength "
        "> 0 (or leave it out to use forcing.temperature), or use run.protocol = \"cooling\"",
        e));
  if (!dissipates && p.forced)
    throw InputError(fmt::format(
        "forcing.strength = {} > 0 with {} = 1 and run.protocol = \"steady\": "
        "nothing dissipates the injected energy, T grows without bound and no steady state "
        "exists; leave forcing.strength out (an elastic gas needs no forcing) or set it to 0",
        format_number(p.strength), c.species.empty() ? "system.restitution" : e));
}

// The collapse detector (run/plan.cpp's collapse_window: 2^20 collisions within 1e-6 of
// 2^20 tau / (5N)) calls a state collapsing when 2^20 collisions span ~2^21 tau_s / N with
// tau_s = tau sqrt(T / T_s) below that: sqrt(T_s / T) > 1e7. T_s <= v_max^2 / 3, so speeds
// up to 1e6 sqrt(T) keep sqrt(T_s / T) <= 5.8e5, a factor 17 below; a speed of 1e300 gave an
// infinite kinetic energy and a run that never ended.
void check_initial_speeds(const Config& c, const RunPlan& p) {
  if (c.system.initial.empty()) return;
  const InitialState s = read_initial_state(c.system.initial, run_species(c));
  const double limit = kMaxInitialSpeed * std::sqrt(p.temperature);
  for (size_t i = 0; i < s.vel.size(); ++i) {
    const double v = std::hypot(s.vel[i].x, s.vel[i].y, s.vel[i].z);  // no overflow
    if (!(v <= limit))
      throw InputError(fmt::format(
          "system.initial = \"{}\": particle {} has speed {} outside the allowed range [0, {}] "
          "(1e6 sqrt(T), T = {} the run's temperature; a state hotter than that would be taken "
          "for a collapse)",
          c.system.initial, i, g6(v), g6(limit), format_number(p.temperature)));
  }
}

void check_memory(const Config& c, const RunPlan& p, const RunCheckOptions& o) {
  const MemoryEstimate m = estimate_memory(c, p, o.replicas_at_once, o.engine_threads);
  const MachineMemory have = machine_memory();
  if (have.available <= 0 || m.total <= have.available) return;
  throw InputError(fmt::format(
      "the run needs about {} of memory ({} per replica: engine {}, FFT grid {}; {} at once) "
      "but this machine has {} ({}): lower system.n_particles, raise measure.fft_spacing, set "
      "measure.correlations = false or run fewer replicas at once (--threads)",
      format_bytes(m.total), format_bytes(m.replica), format_bytes(m.engine),
      format_bytes(m.fft_grid), m.replicas_at_once, format_bytes(have.available), have.source));
}

}  // namespace

// The lattice start (engine/initial_state.hpp) places every sphere on one fcc lattice, which
// must hold the largest: nu <= 0.74 <sigma^3> / sigma_max^3 (about; the lattice's own test is
// run/mixture.hpp's lattice_start_fits).
void check_lattice_start(const Config& c) {
  if (c.species.empty() || !c.system.initial.empty() || lattice_start_fits(c)) return;
  throw InputError(fmt::format(
      "system.volume_fraction = {} is above what the lattice start holds for these species "
      "(about 0.74 <sigma^3> / sigma_max^3 = {:.4g}: every sphere sits on one fcc lattice "
      "spaced for the largest); lower it or the largest species' share",
      format_number(c.system.volume_fraction), lattice_start_limit(c)));
}

void check_run(const Config& c, const RunPlan& p, const RunCheckOptions& options) {
  check_steady(c, p);
  check_lattice_start(c);
  check_initial_speeds(c, p);
  if (options.memory) check_memory(c, p, options);
}

RunPlan validate_run(const Config& c, const RunCheckOptions& options) {
  RunPlan p = make_plan(c);
  check_run(c, p, options);
  return p;
}

RunCheckOptions run_check_options(const Config& c, int threads, int engine_threads) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const auto r = unsigned(std::max<int64_t>(1, c.run.replicas));
  RunCheckOptions o;
  o.replicas_at_once = std::min<unsigned>(r, threads > 0 ? unsigned(threads) : hw);
  o.engine_threads = engine_threads > 0     ? unsigned(engine_threads)
                     : c.engine.threads > 0 ? unsigned(c.engine.threads)
                                            : std::max(1u, hw / o.replicas_at_once);
  return o;
}

void check_advance_target(double now, double t, double collision_time, uint64_t n_particles) {
  const double hi = clock_limit(n_particles) * collision_time;
  if (!(std::isfinite(t) && t >= now && t <= hi))
    throw InputError(fmt::format(
        "Engine.advance_to(t = {}): t is outside the allowed range [{}, {}] (from the engine's "
        "time to 2^52 x 1e-4 / N mean collision times, the end the double-precision clock "
        "resolves)",
        format_number(t), format_number(now), g6(hi)));
}

}  // namespace grangas
