#include "run/summary.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "io/build_info.hpp"
#include "measure/blocking.hpp"
#include "theory/enskog.hpp"
#include "theory/report.hpp"

namespace grangas {

namespace {
template <class F>
measure::Blocking over_sets(const std::vector<Thermo>& sets, F field) {
  std::vector<double> x;
  for (const Thermo& t : sets) x.push_back(field(t));
  return measure::blocking(x);
}
}  // namespace

nlohmann::json make_summary(const SummaryInputs& in) {
  const RunPlan& p = in.plan;
  const auto& s = in.sets;
  nlohmann::json j;
  std::vector<std::string> warnings;
  // mean, std over data sets, blocking standard error (warnings: add_blocking_warnings).
  auto entry = [](const std::string&, const measure::Blocking& b) { return measure::blocking_json(b); };
  j["n_particles"] = p.n;
  j["box_length"] = p.box_length;
  j["volume_fraction"] = p.volume_fraction;
  j["restitution"] = p.restitution;
  j["noise_strength"] = p.forced ? in.eq.strength : 0.0;
  j["seed"] = in.config.run.seed;
  j["samples"] = s.size();
  j["status"] = in.failure.empty() ? "ok" : "failed";
  j["provenance"] = build_info_json();
  if (!in.failure.empty()) j["error"] = in.failure;
  // The steady temperature is the time average over each interval (the KE integral), not a
  // value at one instant of the kick cycle (docs/measurements.md); "snapshot" is Eq. 6 at
  // the data-set instants, the temperature that scales the velocities of f(c) and the a_k.
  const measure::Blocking tavg = over_sets(s, [](const Thermo& t) { return t.mean_temperature; });
  j["temperature"] = entry("temperature", tavg);
  j["temperature"]["target"] = p.temperature;
  j["temperature"]["time_average"] = tavg.mean;
  j["temperature"]["snapshot"] =
      entry("temperature.snapshot", over_sets(s, [](const Thermo& t) { return t.temperature; }));
  const double t_ref = s.empty() ? p.temperature : tavg.mean;
  const double nu = p.volume_fraction, e = p.restitution;
  const double a2 = p.restitution < 1 ? p.a2_hs : 0.0;
  j["collision_frequency"] =
      entry("collision_frequency", over_sets(s, [](const Thermo& t) { return t.collision_frequency; }));
  j["collision_frequency"]["enskog"] = theory::collision_frequency(nu, t_ref, a2);
  // Above the stated normal speed only: blind to near-collapse recollisions (docs/collapse.md).
  j["collision_frequency"]["fast"] = entry(
      "collision_frequency.fast", over_sets(s, [](const Thermo& t) { return t.collision_frequency_fast; }));
  j["collision_frequency"]["fast"]["speed_cut"] = kFastSpeed;
  j["pressure"] = entry("pressure", over_sets(s, [](const Thermo& t) { return t.pressure; }));
  j["pressure"]["enskog"] = theory::compressibility_factor(e, nu);
  double pmax = 0;
  for (const Thermo& t : s) pmax = std::max(pmax, t.momentum);
  j["momentum_max_abs"] = pmax;
  j["energy_balance"] = {
      {"injected_rate", over_sets(s, [](const Thermo& t) { return t.injected_rate; }).mean},
      {"dissipated_rate", over_sets(s, [](const Thermo& t) { return t.dissipated_rate; }).mean},
      {"units", "energy per particle per unit time"}};
  const EngineStats& a = in.start;
  const EngineStats& b = in.end;
  const uint64_t events = (b.collisions - a.collisions) + (b.cell_crossings - a.cell_crossings) +
                          (b.kick_events - a.kick_events) + (b.stale_events - a.stale_events);
  j["events"] = {{"collisions", b.collisions - a.collisions},
                 {"kicks", b.kicks - a.kicks},
                 {"kick_events", b.kick_events - a.kick_events},
                 {"cell_crossings", b.cell_crossings - a.cell_crossings},
                 {"stale_events", b.stale_events - a.stale_events},
                 {"guarded_collisions", b.guarded_collisions - a.guarded_collisions},
                 {"wall_seconds", in.wall_seconds},
                 {"events_per_second", events / std::max(in.wall_seconds, 1e-9)},
                 {"collisions_per_second", (b.collisions - a.collisions) / std::max(in.wall_seconds, 1e-9)}};
  const uint64_t coll = b.collisions - a.collisions;
  const double guarded = coll ? double(b.guarded_collisions - a.guarded_collisions) / coll : 0.0;
  nlohmann::json hist = nlohmann::json::array();
  for (int k = 0; k < kSpeedBins; ++k) hist.push_back(b.approach_speed[k] - a.approach_speed[k]);
  j["collapse"] = {{"model", in.config.engine.collapse_model},
                   {"guarded_fraction", guarded},
                   {"tc_fraction", coll ? double(b.tc_elastic - a.tc_elastic) / coll : 0.0},
                   {"approach_speed_counts", hist},
                   {"approach_speed_edges", "bin 0: g_n < 1e-13 sqrt(T); bin k: [1e(k-14), 1e(k-13)) sqrt(T); bin 15: >= 10 sqrt(T)"}};
  if (in.config.engine.collapse_model == "tc") j["collapse"]["tc_time"] = in.config.engine.tc_time;
  // A guarded collision is elastic by fiat: above 1 % they change the physics.
  if (guarded > 0.01)
    warnings.push_back(fmt::format(
        "warning: {:.2f} % of the collisions were guarded (made elastic below engine.collapse_guard); "
        "the gas is near inelastic collapse (docs/collapse.md)",
        100 * guarded));
  j["equilibration"] = {{"stages", in.eq.stages},      {"steady", in.eq.steady},
                        {"drift", in.eq.drift},        {"drift_allowed", in.eq.drift_allowed},
                        {"temperature", in.eq.temperature}};
  j["time"] = {{"mean_collision_time", p.collision_time},
               {"data_set_interval", p.data_set_interval},
               {"mean_kick_interval", p.mean_kick_interval},
               {"kick_interval", p.kick_interval},
               {"kicked", p.kicked},
               {"measured", in.measured_time}};
  j["theory"] = theory::theory_json(e, nu, t_ref, std::nullopt);
  if (!p.note.empty()) j["note"] = p.note;
  j["warnings"] = warnings;
  return j;
}

nlohmann::json run_scalars(const nlohmann::json& summary) {
  nlohmann::json flat = nlohmann::json::object();
  for (const auto& [k, v] : summary.items()) {
    if (v.is_primitive()) flat[k] = v;
    else if (v.is_object())
      for (const auto& [k2, v2] : v.items())
        if (v2.is_primitive()) flat[k + "." + k2] = v2;
  }
  return flat;
}

std::string summary_text(const nlohmann::json& j) {
  // mean +- standard error (blocking), then the spread over data sets (std), as the paper.
  auto val = [](const nlohmann::json& e, const char* k) {
    return e.contains(k) && e[k].is_number() ? e[k].get<double>() : std::nan("");
  };
  auto line = [](const char* label, const nlohmann::json& e, const std::string& extra) {
    return measure::blocking_line(label, e, extra);
  };
  std::string out = fmt::format(
      "N = {}, nu = {:.4f}, e = {}, F = {:.5g}, {} data sets\n", j["n_particles"].get<int64_t>(),
      j["volume_fraction"].get<double>(), j["restitution"].get<double>(),
      j["noise_strength"].get<double>(), j["samples"].get<int64_t>());
  out += line("temperature", j["temperature"],
              fmt::format(" target {:.4g}", val(j["temperature"], "target")));
  out += line("collision frequency", j["collision_frequency"],
              fmt::format(" Enskog {:.5f}", val(j["collision_frequency"], "enskog")));
  if (j["collision_frequency"].contains("fast"))
    out += line("  with g_n > 1e-3", j["collision_frequency"]["fast"], "");
  out += line("p / (n T)", j["pressure"], fmt::format(" Enskog {:.5f}", val(j["pressure"], "enskog")));
  if (j.contains("sonine") && j["sonine"].contains("a2"))
    out += line("a2 (Eq. 20)", j["sonine"]["a2"],
                fmt::format(" van Noije-Ernst {:.5f}, MM {:.5f}", j["theory"]["a2_hs"].get<double>(),
                            j["theory"]["a2_mm"].get<double>()));
  if (j.contains("collapse"))
    out += fmt::format("  guarded collisions   {:.3g} %\n", 100 * val(j["collapse"], "guarded_fraction"));
  out += fmt::format("  events               {} collisions, {} kicks, {:.3g} events/s, {:.1f} s\n",
                     j["events"]["collisions"].get<uint64_t>(), j["events"]["kicks"].get<uint64_t>(),
                     val(j["events"], "events_per_second"), val(j["events"], "wall_seconds"));
  if (j.contains("warnings"))
    for (const auto& w : j["warnings"]) out += "  " + w.get<std::string>() + "\n";
  return out;
}

}  // namespace grangas
