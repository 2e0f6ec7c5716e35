// run/cooling_ensemble.cpp — the ensemble of R cooling replicas (see cooling.hpp): the mean
// time series with its standard error over the replicas, and the analysis of the mean series.
#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

#include "run/cooling.hpp"

namespace grangas {

namespace {

// Every double of a sample that is averaged, by name (the names of cooling.json's series).
const std::vector<std::pair<const char*, std::function<double&(CoolingPoint&)>>>& fields() {
  static const std::vector<std::pair<const char*, std::function<double&(CoolingPoint&)>>> f = {
      {"time", [](CoolingPoint& p) -> double& { return p.time; }},
      {"collisions_per_particle", [](CoolingPoint& p) -> double& { return p.collisions; }},
      {"temperature", [](CoolingPoint& p) -> double& { return p.obs.temperature; }},
      {"haff_temperature", [](CoolingPoint& p) -> double& { return p.haff_temperature; }},
      {"a2", [](CoolingPoint& p) -> double& { return p.obs.a2; }},
      {"a3", [](CoolingPoint& p) -> double& { return p.obs.a3; }},
      {"collision_frequency", [](CoolingPoint& p) -> double& { return p.collision_frequency; }},
      {"mean_temperature", [](CoolingPoint& p) -> double& { return p.mean_temperature; }},
      {"shear_temperature", [](CoolingPoint& p) -> double& { return p.obs.shear_temperature; }},
      {"longitudinal_temperature",
       [](CoolingPoint& p) -> double& { return p.obs.longitudinal_temperature; }},
      {"density_mode", [](CoolingPoint& p) -> double& { return p.obs.density_mode; }},
      {"density_contrast", [](CoolingPoint& p) -> double& { return p.obs.density_contrast; }}};
  return f;
}

}  // namespace

std::string cooling_ensemble_json(const Config& config,
                                  const std::vector<std::vector<CoolingPoint>>& reps,
                                  const std::string& failure) {
  size_t m = 0;
  for (const auto& r : reps) m = std::max(m, r.size());
  std::vector<CoolingPoint> mean(m);
  nlohmann::json errors, haff_ratio = nlohmann::json::array(),
                         haff_ratio_error = nlohmann::json::array();
  for (const auto& [name, get] : fields()) errors[name] = nlohmann::json::array();
  for (size_t k = 0; k < m; ++k) {
    std::vector<CoolingPoint> at;
    for (const auto& r : reps)
      if (k < r.size()) at.push_back(r[k]);
    const double n = double(at.size());
    mean[k] = at.front();
    auto stat = [&](const std::function<double(CoolingPoint&)>& get, double& mu, double& se) {
      mu = 0;
      for (CoolingPoint& p : at) mu += get(p) / n;
      double s = 0;
      for (CoolingPoint& p : at) s += (get(p) - mu) * (get(p) - mu);
      se = at.size() > 1 ? std::sqrt(s / (n - 1) / n) : 0.0;
    };
    for (const auto& [name, get] : fields()) {
      double mu = 0, se = 0;
      stat(get, mu, se);
      get(mean[k]) = mu;
      errors[name].push_back(se);
    }
    double mu = 0, se = 0;  // T / T_Haff replica by replica: each has its own T0 and t0
    stat([](CoolingPoint& p) { return p.obs.temperature / p.haff_temperature; }, mu, se);
    haff_ratio.push_back(mu);
    haff_ratio_error.push_back(se);
    uint64_t guarded = 0;  // guarded collisions: summed over the replicas
    for (const CoolingPoint& p : at) guarded += p.guarded;
    mean[k].guarded = guarded;
  }
  const CoolingAnalysis an = analyse_cooling(mean, config);
  nlohmann::json j = nlohmann::json::parse(cooling_json(config, mean, an, failure));
  j["replicas"] = reps.size();
  j["series_error"] = errors;
  j["series"]["temperature_over_haff"] = haff_ratio;
  j["series_error"]["temperature_over_haff"] = haff_ratio_error;
  nlohmann::json per = nlohmann::json::array();
  for (const auto& r : reps) {
    const CoolingAnalysis a = analyse_cooling(r, config);
    auto maybe = [](double x) { return x < 0 ? nlohmann::json(nullptr) : nlohmann::json(x); };
    per.push_back({{"haff_departure_collisions", maybe(a.haff_departure_collisions)},
                   {"shear_departure_collisions", maybe(a.shear_departure_collisions)},
                   {"shear_growth_per_collision", a.shear_growth},
                   {"a2_scaling", a.a2_mean}});
  }
  j["replica_analysis"] = per;
  return j.dump(1) + "\n";
}

}  // namespace grangas
