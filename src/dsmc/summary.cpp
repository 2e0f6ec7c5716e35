// dsmc/summary.cpp — summary.json of a DSMC run: the run's own numbers (temperature, collision
// frequency, energy balance, time unit), the Sampler's measurement keys (sonine.a2.mean, ...,
// the same as `grangas run`), the theory (theory_json, with a2_two_term, a2_mm_exact, ...) and
// a `dsmc` block with the method's parameters and counters.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dsmc/simulate.hpp"
#include "io/build_info.hpp"
#include "io/protocol.hpp"
#include "measure/blocking.hpp"
#include "theory/hcs.hpp"
#include "theory/mixture_report.hpp"
#include "theory/report.hpp"

namespace grangas::dsmc {

namespace {

// mean, std over data sets and the blocking standard error, as the MD (run/summary.cpp).
template <class F>
measure::Blocking over_sets(const std::vector<SetRecord>& sets, F field) {
  std::vector<double> x;
  for (const SetRecord& r : sets) x.push_back(field(r));
  return measure::blocking(x);
}
template <class F>
nlohmann::json blocked(const std::vector<SetRecord>& sets, F field) {
  return measure::blocking_json(over_sets(sets, field));
}

// The `species` block of a mixture: per species its parameters, T_s, T_s / T (T the mixture's
// temperature at the same data set) and a2_s over the data sets (blocking standard errors),
// beside the theory's ratio.
nlohmann::json species_block(const DsmcPlan& p, const std::vector<SetRecord>& sets) {
  nlohmann::json out = nlohmann::json::array();
  for (size_t s = 0; s < p.mixture.size(); ++s) {
    const auto& sp = p.mixture.species[s];
    nlohmann::json j;
    j["name"] = s < p.mixture.names.size() ? p.mixture.names[s] : std::to_string(s);
    j["diameter"] = sp.diameter;
    j["mass"] = sp.mass;
    j["count"] = p.mixture.counts[s];
    j["temperature"] = blocked(sets, [&](const SetRecord& x) { return x.species_temperature[s]; });
    j["temperature_ratio"] =
        blocked(sets, [&](const SetRecord& x) { return x.species_temperature[s] / x.temperature; });
    j["temperature_ratio"]["theory"] = p.ratio_theory[s];
    j["a2"] = blocked(sets, [&](const SetRecord& x) { return x.species_a2[s]; });
    out.push_back(j);
  }
  return out;
}

}  // namespace

nlohmann::json dsmc_summary(const Config& config, const DsmcResult& r) {
  const DsmcPlan& p = r.plan;
  const auto& s = r.sets;
  nlohmann::json j;
  j["method"] = "dsmc";
  j["n_particles"] = p.n;
  j["box_length"] = p.box_length;
  j["volume_fraction"] = p.volume_fraction;
  j["restitution"] = p.restitution;
  j["noise_strength"] = p.forced ? p.strength : 0.0;
  j["seed"] = config.run.seed;
  j["samples"] = s.size();
  j["status"] = "ok";
  j["provenance"] = build_info_json();
  // As the MD: `temperature` is the time average over each interval, `snapshot` Eq. 6 at the
  // data-set instants (the temperature that scales f(c) and the a_k).
  const measure::Blocking tavg =
      over_sets(s, [](const SetRecord& x) { return x.mean_temperature; });
  const double t_avg = tavg.mean;
  j["temperature"] = measure::blocking_json(tavg);
  j["temperature"]["target"] = p.temperature;
  j["temperature"]["time_average"] = t_avg;
  j["temperature"]["snapshot"] = blocked(s, [](const SetRecord& x) { return x.temperature; });
  const double t_ref = s.empty() ? p.temperature : t_avg;
  j["collision_frequency"] = blocked(s, [](const SetRecord& x) { return x.collision_frequency; });
  j["collision_frequency"]["enskog"] = plan_collision_frequency(p, t_ref);
  double pmax = 0;
  for (const SetRecord& x : s) pmax = std::max(pmax, x.momentum);
  j["momentum_max_abs"] = pmax;
  j["energy_balance"] = {
      {"injected_rate", over_sets(s, [](const SetRecord& x) { return x.injected_rate; }).mean},
      {"dissipated_rate", over_sets(s, [](const SetRecord& x) { return x.dissipated_rate; }).mean},
      {"units", "energy per particle per unit time"}};
  j["time"] = {{"mean_collision_time", p.collision_time},
               {"time_step", p.time_step},
               {"data_set_interval", p.data_set_interval},
               {"measured", p.data_set_interval * double(s.size())}};
  j["equilibration"] = {{"steps", p.equilibration_steps},
                        {"temperature", r.equilibrated_temperature},
                        {"wall_seconds", r.equilibration_seconds}};
  const bool mix = !p.mixture.empty();
  j["theory"] = mix ? theory::mixture_json(p.mixture_state(), t_ref)
                    : theory::theory_json(p.restitution, p.volume_fraction, t_ref, std::nullopt);
  if (mix) j["species"] = species_block(p, s);
  const double accept =
      r.stats.candidates > 0 ? double(r.stats.collisions) / double(r.stats.candidates) : 0.0;
  j["dsmc"] = {
      {"kernel", kernel_name(p.kernel)},
      {"time_step_tau", config.dsmc.time_step},
      {"groups", r.groups},
      {"group_size", std::min<int64_t>(config.dsmc.group_size, p.n)},
      {"threads", config.dsmc.threads},
      {"splitting", "Strang: noise dt/2, collisions dt, noise dt/2"},
      {"steps", r.stats.steps},
      {"candidates", r.stats.candidates},
      {"collisions", r.stats.collisions},
      {"acceptance", accept},
      {"majorant_raises", r.stats.majorant_raises},
      {"wall_seconds", r.wall_seconds},
      {"collisions_per_second",
       double(r.stats.collisions) / std::max(r.wall_seconds - r.equilibration_seconds, 1e-9)}};
  if (!p.note.empty()) j["note"] = p.note;
  const nlohmann::json measured = r.sampler.summary_json();
  for (const auto& [key, value] : measured.items())
    if (!j.contains(key)) j[key] = value;
  // The blocking standard errors of the a_k (sonine.aK.se), also kept under their old key.
  nlohmann::json se = nlohmann::json::object();
  if (j.contains("sonine")) {
    for (const auto& [key, value] : j["sonine"].items())
      if (value.contains("se") && value["se"].is_number()) se[key] = value["se"];
  }
  j["dsmc"]["sonine_standard_error"] = se;
  const bool hs = p.kernel == Kernel::HardSpheres;
  j["protocol"] = config.run.protocol;
  if (mix) {  // the one-species theory and Sampler keys do not apply
    j["dsmc"]["temperature_ratio_theory"] =
        j["theory"][protocol_of(config) == Protocol::Cooling || !p.forced ? "cooling" : "heated"]
         ["temperature_ratio"];
    if (protocol_of(config) == Protocol::Cooling)
      j["dsmc"]["scaled_cooling_rate"] =
          j["energy_balance"]["dissipated_rate"].get<double>() / (1.5 * p.temperature);
    j["warnings"] = measure::blocking_warnings(j);
    return j;
  }
  j["dsmc"]["a2_theory"] = hs ? j["theory"]["a2_two_term"] : j["theory"]["a2_mm_exact"];
  j["dsmc"]["a2_theory_name"] = hs ? "a2_two_term" : "a2_mm_exact";
  if (protocol_of(config) == Protocol::Cooling) {
    // The scaling state of free cooling (theory/hcs.hpp); the driven-state keys above do not
    // apply to it. The cooling rate in the scaling state is the dissipation at T = target.
    const theory::SonineTwoTerm two = theory::hcs_two_term_linear(p.restitution);
    j["theory"]["a2_hcs"] = theory::a2_hcs(3, p.restitution);
    j["theory"]["a2_hcs_two_term"] = two.a2;
    j["theory"]["a3_hcs_two_term"] = two.a3;
    j["dsmc"]["a2_theory"] = hs ? nlohmann::json(two.a2) : nlohmann::json(nullptr);
    j["dsmc"]["a2_theory_name"] = hs ? "a2_hcs_two_term" : "none";
    j["dsmc"]["scaled_cooling_rate"] =
        j["energy_balance"]["dissipated_rate"].get<double>() / (1.5 * p.temperature);
  }
  // The MD's warnings: correlated data sets, blocking without a plateau.
  j["warnings"] = measure::blocking_warnings(j);
  return j;
}

std::string dsmc_summary_text(const nlohmann::json& j) {
  // The MD's layout (run/summary.cpp): mean +- standard error (blocking), then std.
  auto num = [&](const char* a, const char* b) { return j.at(a).at(b).get<double>(); };
  auto has = [&](const char* k) {
    return j.contains("sonine") && j["sonine"].contains(k) && j["sonine"][k]["mean"].is_number();
  };
  std::string out =
      fmt::format("DSMC ({}), N = {}, nu = {:.4f}, e = {}, F = {:.5g}, {} data sets\n",
                  j["dsmc"]["kernel"].get<std::string>(), j["n_particles"].get<int64_t>(),
                  j["volume_fraction"].get<double>(), j["restitution"].get<double>(),
                  j["noise_strength"].get<double>(), j["samples"].get<int64_t>());
  if (j.contains("species"))
    for (const auto& sp : j["species"]) {
      out += measure::blocking_line(
          fmt::format("T_s/T {}", sp["name"].get<std::string>()), sp["temperature_ratio"],
          fmt::format(" theory {:.5f}", sp["temperature_ratio"]["theory"].get<double>()));
      out +=
          measure::blocking_line(fmt::format("a2_s {}", sp["name"].get<std::string>()), sp["a2"]);
    }
  out += measure::blocking_line("temperature", j["temperature"],
                                fmt::format(" target {:.4g}", num("temperature", "target")));
  out +=
      measure::blocking_line("collision frequency", j["collision_frequency"],
                             fmt::format(" Enskog {:.5f}", num("collision_frequency", "enskog")));
  const auto& t = j["theory"];
  if (j.value("protocol", "") == "cooling" && has("a2")) {
    out += measure::blocking_line(
        "a2 (Eq. 20), HCS", j["sonine"]["a2"],
        fmt::format(" van Noije-Ernst {:.5f}, two-term {:.5f}", t["a2_hcs"].get<double>(),
                    t["a2_hcs_two_term"].get<double>()));
    if (has("a3"))
      out += measure::blocking_line(
          "a3 (Eq. 20), HCS", j["sonine"]["a3"],
          fmt::format(" two-term {:.5f}", t["a3_hcs_two_term"].get<double>()));
  } else if (has("a2")) {
    out += measure::blocking_line(
        "a2 (Eq. 20)", j["sonine"]["a2"],
        fmt::format(" van Noije-Ernst {:.5f}, two-term {:.5f} (nonlinear {:.5f}), MM {:.5f}, "
                    "MM exact {:.5f}",
                    t["a2_hs"].get<double>(), t["a2_two_term"].get<double>(),
                    t["a2_two_term_nonlinear"].get<double>(), t["a2_mm"].get<double>(),
                    t["a2_mm_exact"].get<double>()));
    if (has("a3")) out += measure::blocking_line("a3 (Eq. 20)", j["sonine"]["a3"]);
  }
  out += fmt::format("  {} collisions, acceptance {:.3f}, {:.3g} collisions/s, {:.1f} s\n",
                     j["dsmc"]["collisions"].get<uint64_t>(), j["dsmc"]["acceptance"].get<double>(),
                     j["dsmc"]["collisions_per_second"].get<double>(),
                     j["dsmc"]["wall_seconds"].get<double>());
  if (j.contains("warnings"))
    for (const auto& w : j["warnings"]) out += "  " + w.get<std::string>() + "\n";
  return out;
}

}  // namespace grangas::dsmc
