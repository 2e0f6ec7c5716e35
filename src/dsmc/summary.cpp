// dsmc/summary.cpp — summary.json of a DSMC run: the run's own numbers (temperature, collision
// frequency, energy balance, time unit), the Sampler's measurement keys (sonine.a2.mean, ...,
// the same as `grangas run`), the theory (theory_json, with a2_two_term, a2_mm_exact, ...) and
// a `dsmc` block with the method's parameters and counters.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dsmc/simulate.hpp"
#include "theory/hcs.hpp"
#include "theory/report.hpp"

namespace grangas::dsmc {

namespace {

template <class F>
nlohmann::json mean_std(const std::vector<SetRecord>& sets, F field) {
  double m = 0, s = 0;
  for (const SetRecord& r : sets) m += field(r);
  if (!sets.empty()) m /= double(sets.size());
  for (const SetRecord& r : sets) s += (field(r) - m) * (field(r) - m);
  const double sd = sets.size() > 1 ? std::sqrt(s / double(sets.size() - 1)) : 0.0;
  return {{"mean", m}, {"std", sd}};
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
  j["temperature"] = mean_std(s, [](const SetRecord& x) { return x.temperature; });
  j["temperature"]["target"] = p.temperature;
  const double t_avg = mean_std(s, [](const SetRecord& x) { return x.mean_temperature; })["mean"];
  j["temperature"]["time_average"] = t_avg;
  const double t_ref = s.empty() ? p.temperature : t_avg;
  j["collision_frequency"] = mean_std(s, [](const SetRecord& x) { return x.collision_frequency; });
  j["collision_frequency"]["enskog"] = plan_collision_frequency(p, t_ref);
  double pmax = 0;
  for (const SetRecord& x : s) pmax = std::max(pmax, x.momentum);
  j["momentum_max_abs"] = pmax;
  j["energy_balance"] = {
      {"injected_rate", mean_std(s, [](const SetRecord& x) { return x.injected_rate; })["mean"]},
      {"dissipated_rate",
       mean_std(s, [](const SetRecord& x) { return x.dissipated_rate; })["mean"]},
      {"units", "energy per particle per unit time"}};
  j["time"] = {{"mean_collision_time", p.collision_time},
               {"time_step", p.time_step},
               {"data_set_interval", p.data_set_interval},
               {"measured", p.data_set_interval * double(s.size())}};
  j["equilibration"] = {{"steps", p.equilibration_steps},
                        {"temperature", r.equilibrated_temperature},
                        {"wall_seconds", r.equilibration_seconds}};
  j["theory"] = theory::theory_json(p.restitution, p.volume_fraction, t_ref, std::nullopt);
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
  // Standard errors of the mean over data sets (the samplers give the spread, std).
  const double m = double(std::max<std::size_t>(s.size(), 1));
  nlohmann::json se = nlohmann::json::object();
  if (j.contains("sonine")) {
    for (const auto& [key, value] : j["sonine"].items())
      if (value["std"].is_number()) se[key] = value["std"].get<double>() / std::sqrt(m);
  }
  j["dsmc"]["sonine_standard_error"] = se;
  const bool hs = p.kernel == Kernel::HardSpheres;
  j["dsmc"]["a2_theory"] = hs ? j["theory"]["a2_two_term"] : j["theory"]["a2_mm_exact"];
  j["dsmc"]["a2_theory_name"] = hs ? "a2_two_term" : "a2_mm_exact";
  j["protocol"] = config.run.protocol;
  if (config.run.protocol == "cooling") {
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
  return j;
}

std::string dsmc_summary_text(const nlohmann::json& j) {
  auto num = [&](const char* a, const char* b) { return j.at(a).at(b).get<double>(); };
  std::string out =
      fmt::format("DSMC ({}), N = {}, nu = {:.4f}, e = {}, F = {:.5g}, {} data sets\n",
                  j["dsmc"]["kernel"].get<std::string>(), j["n_particles"].get<int64_t>(),
                  j["volume_fraction"].get<double>(), j["restitution"].get<double>(),
                  j["noise_strength"].get<double>(), j["samples"].get<int64_t>());
  out += fmt::format("  temperature          {:.5f} +- {:.5f} (target {:.4g})\n",
                     num("temperature", "mean"), num("temperature", "std"),
                     num("temperature", "target"));
  out += fmt::format("  collision frequency  {:.5f} +- {:.5f} (theory {:.5f})\n",
                     num("collision_frequency", "mean"), num("collision_frequency", "std"),
                     num("collision_frequency", "enskog"));
  if (j.value("protocol", "") == "cooling" && j["sonine"]["a2"]["mean"].is_number()) {
    out += fmt::format(
        "  HCS scaling state: a2 = {:.5f} +- {:.5f} (s.e.), a3 = {:.5f}; theory: van Noije-Ernst "
        "{:.5f}, two-term {:.5f} / {:.5f}\n",
        j["sonine"]["a2"]["mean"].get<double>(),
        j["dsmc"]["sonine_standard_error"].value("a2", 0.0),
        j["sonine"].contains("a3") ? j["sonine"]["a3"]["mean"].get<double>() : 0.0,
        j["theory"]["a2_hcs"].get<double>(), j["theory"]["a2_hcs_two_term"].get<double>(),
        j["theory"]["a3_hcs_two_term"].get<double>());
  } else if (j.contains("sonine") && j["sonine"]["a2"]["mean"].is_number()) {
    const auto& t = j["theory"];
    out += fmt::format(
        "  a2 (Eq. 20)          {:.5f} +- {:.5f} (s.e.; std {:.5f})\n"
        "    theory: van Noije-Ernst {:.5f}, two-term {:.5f} (nonlinear {:.5f}), "
        "MM Eq. 16 {:.5f}, MM exact {:.5f}\n",
        j["sonine"]["a2"]["mean"].get<double>(),
        j["dsmc"]["sonine_standard_error"].value("a2", 0.0), j["sonine"]["a2"]["std"].get<double>(),
        t["a2_hs"].get<double>(), t["a2_two_term"].get<double>(),
        t["a2_two_term_nonlinear"].get<double>(), t["a2_mm"].get<double>(),
        t["a2_mm_exact"].get<double>());
  }
  if (j.contains("sonine") && j["sonine"].contains("a3") && j["sonine"]["a3"]["mean"].is_number())
    out += fmt::format("  a3 (Eq. 20)          {:.5f} +- {:.5f} (s.e.)\n",
                       j["sonine"]["a3"]["mean"].get<double>(),
                       j["dsmc"]["sonine_standard_error"].value("a3", 0.0));
  out += fmt::format("  {} collisions, acceptance {:.3f}, {:.3g} collisions/s, {:.1f} s\n",
                     j["dsmc"]["collisions"].get<uint64_t>(), j["dsmc"]["acceptance"].get<double>(),
                     j["dsmc"]["collisions_per_second"].get<double>(),
                     j["dsmc"]["wall_seconds"].get<double>());
  return out;
}

}  // namespace grangas::dsmc
