// run/equilibrate.cpp — the equilibration protocol, one stage at a time (see equilibrate.hpp).
#include "run/equilibrate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace grangas {

namespace {
constexpr int kStages = 5, kMaxExtra = 5;

double mean_t(const EngineStats& a, const EngineStats& b, double dt, uint32_t n) {
  return 2.0 * (b.ke_integral - a.ke_integral) / (3.0 * n * dt);
}
}  // namespace

EquilibrationState start_equilibration(const RunPlan& plan, double drift_tolerance) {
  EquilibrationState st;
  st.result.strength = plan.strength;
  // Statistical floor: the relative fluctuation of T over N particles, sqrt(2 / 3N), four times.
  st.result.drift_allowed = drift_tolerance + 4.0 * std::sqrt(2.0 / (3.0 * plan.n));
  return st;
}

bool equilibrate_stage(Engine& eng, const RunPlan& plan, EquilibrationState& st,
                       const std::function<void(const std::string&)>& log,
                       const Engine::Interrupt& interrupt) {
  EquilibrationResult& r = st.result;
  const int s = r.stages;
  const double half = 0.5 * plan.equilibration_time / kStages;
  if (!st.in_stage) {
    st.in_stage = true;
    st.first_half_done = false;
    st.stage_t0 = eng.time();
    st.a = eng.stats();
  }
  if (!st.first_half_done) {
    if (!eng.advance_to(st.stage_t0 + half, interrupt)) return false;
    st.b = eng.stats();
    st.first_half_done = true;
  }
  // The second half ends half after the first one's end (as (t0 + half) + half, not t0 + 2 half).
  if (!eng.advance_to((st.stage_t0 + half) + half, interrupt)) return false;
  st.in_stage = false;
  const EngineStats c = eng.stats();
  const double t1 = mean_t(st.a, st.b, half, plan.n), t2 = mean_t(st.b, c, half, plan.n);
  r.temperature = t2;
  r.drift = std::abs(t2 - t1) / (0.5 * (t1 + t2));
  r.stages = s + 1;
  if (plan.refine && s < kStages - 1 && t2 > 0) {
    r.strength *= std::pow(plan.temperature / t2, 1.5);
    eng.set_noise_strength(r.strength);
    log(fmt::format("equilibration stage {}: T = {:.5f} -> F = {:.6g}", s + 1, t2, r.strength));
    return true;
  }
  log(fmt::format("equilibration stage {}: T = {:.5f}, drift {:.4f} (allowed {:.4f})", s + 1, t2,
                  r.drift, r.drift_allowed));
  if (s >= kStages - 1 && r.drift <= r.drift_allowed) {
    r.steady = true;
    st.done = true;
  } else if (r.stages >= kStages + kMaxExtra) {
    st.done = true;
  }
  if (st.done && !r.steady)
    log("warning: the temperature still drifts after the longest equilibration");
  return true;
}

EquilibrationResult equilibrate(Engine& eng, const RunPlan& plan, double drift_tolerance,
                                const std::function<void(const std::string&)>& log,
                                const std::function<void(double)>& progress) {
  EquilibrationState st = start_equilibration(plan, drift_tolerance);
  while (!st.done) {
    equilibrate_stage(eng, plan, st, log);
    progress(std::min(1.0, double(st.result.stages) / kStages));
  }
  return st.result;
}

}  // namespace grangas
