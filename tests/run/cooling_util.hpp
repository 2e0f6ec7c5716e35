// tests/run/cooling_util.hpp — helpers of the free-cooling tests: a cooling run from config
// overrides with its cooling.json, seeds of an unstable box and their check against linear
// stability (shared by the CI and the long instability tests), Haff's law and the scaled a2.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dsmc/simulate.hpp"
#include "io/config.hpp"
#include "theory/enskog.hpp"
#include "util/test_util.hpp"

namespace grangas::testing_cooling {

using testing_util::fresh_dir;
using testing_util::read_json;

inline nlohmann::json run_cooling_json(const std::vector<std::string>& sets,
                                       const std::filesystem::path& dir, int want_exit = 0) {
  return testing_util::run_json(sets, dir, "cooling.json", want_exit);
}

// The last line of DIR/run.log (the cooling report).
inline std::string last_log_line(const std::filesystem::path& dir) {
  std::ifstream in(dir / "run.log");
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// Seeds of an unstable box (e = 0.5); the growth rates of the seeds give the statistical error.
// `dirs`, if given, receives the run directories.
inline std::vector<nlohmann::json> unstable_runs(
    int n, double nu, int seeds, double collisions, int samples, const std::string& tag,
    std::vector<std::filesystem::path>* dirs = nullptr) {
  std::vector<nlohmann::json> runs;
  for (int s = 1; s <= seeds; ++s) {
    const std::filesystem::path dir = fresh_dir(tag + std::to_string(s));
    if (dirs) dirs->push_back(dir);
    runs.push_back(run_cooling_json(
        {"system.n_particles=" + std::to_string(n), "system.volume_fraction=" + std::to_string(nu),
         "system.restitution=0.5", "forcing.kind=none", "run.protocol=cooling",
         "run.equilibration=10", "run.cooling_collisions=" + std::to_string(collisions),
         "run.cooling_samples=" + std::to_string(samples), "run.seed=" + std::to_string(s)},
        dir));
  }
  return runs;
}

// Checks one ensemble of seeds of the unstable box against linear stability.
inline void check_against_linear_stability(const std::vector<nlohmann::json>& runs) {
  const int seeds = int(runs.size());
  double g = 0, g2 = 0, c = 0, c2 = 0, pred = 0;
  for (const nlohmann::json& j : runs) {
    const nlohmann::json &a = j["analysis"], &th = j["theory"];
    EXPECT_FALSE(th["shear_stable"].get<bool>());
    EXPECT_FALSE(a["homogeneous"].get<bool>());
    ASSERT_FALSE(a["shear_departure_time"].is_null());
    ASSERT_FALSE(a["shear_departure_predicted_collisions"].is_null());
    ASSERT_GE(a["shear_growth_samples"].get<int>(), 5);
    const double gi = a["shear_growth_per_collision"], ci = a["shear_departure_collisions"];
    g += gi / seeds;
    g2 += gi * gi;
    c += ci / seeds;
    c2 += ci * ci;
    pred += a["shear_departure_predicted_collisions"].get<double>() / seeds;
  }
  const double theory = runs[0]["analysis"]["shear_growth_theory_per_collision"].get<double>();
  const double se_g = std::sqrt((g2 - seeds * g * g) / (seeds - 1) / seeds);
  const double se_c = std::sqrt((c2 - seeds * c * c) / (seeds - 1) / seeds);
  // The schedule's spacing at the departure: the departure is the first sample past 4 T_Haff,
  // so it is late by up to one spacing (geometric: c (ratio - 1)).
  const std::vector<double> cs = runs[0]["series"]["collisions_per_particle"];
  const double spacing = c * (cs[cs.size() - 1] / cs[cs.size() - 2] - 1.0);
  std::cout << "growth per collision " << g << " +- " << se_g << " (theory " << theory
            << "); shear departure at c = " << c << " +- " << se_c << " (linear stability " << pred
            << ", sample spacing " << spacing << ")\n";
  // The growth of ln(T_shear / T) per collision: the seeds' mean against the theory's
  // (zeta - 2 eta k_min^2 / n) / omega within 4 of its standard errors (spread over seeds).
  EXPECT_NEAR(g, theory, 4.0 * se_g);
  // The departure: the mean over seeds against ln(4 / (T_shear / T)(0)) / growth within 4
  // standard errors and one sample spacing.
  EXPECT_NEAR(c, pred, 4.0 * se_c + spacing);
}

// Haff's law within the statistical error at every sample of seeds of a box below L_c, and
// the report saying the runs stayed homogeneous. Returns the decades of T followed.
inline double check_haff_and_homogeneous(const std::vector<nlohmann::json>& runs, double e, int n,
                                         const std::filesystem::path& first_dir) {
  const nlohmann::json& j0 = runs[0];
  EXPECT_TRUE(j0["theory"]["shear_stable"].get<bool>());
  const int seeds = int(runs.size());
  const size_t m = j0["series"]["time"].size();
  // The theory: Haff's law with the Enskog cooling rate zeta = zeta_E(T) (1 + 3 a2 / 16) at the
  // gas's own a2(t) (van Noije & Ernst's first Sonine correction). The run's haff_temperature
  // holds a2 at its scaling value from t = 0, but the gas starts Maxwellian (a2 = 0) and its a2
  // relaxes over the first few collisions (to 0.048 here, against 0.0525 of the first Sonine
  // approximation), so it cools slower at first: ln(T / T_Haff) settles at ~+0.005, more than
  // the 4 standard errors below (0.004 at 24 seeds), and a pass or a failure depended on the
  // realisation. With zeta = zeta_1(a2) sqrt(T), T^(-1/2) grows by (1/2) integral zeta_1(a2) dt,
  // which the trapezoid gives exactly for a2 linear between samples; a2(t) is the mean over
  // the seeds (its noise, ~0.004 per sample, moves ln T by < 0.001).
  std::vector<double> a2_mean(m, 0.0);
  for (const auto& j : runs)
    for (size_t k = 0; k < m; ++k) a2_mean[k] += j["series"]["a2"][k].get<double>() / seeds;
  auto theory_temperature = [&](const nlohmann::json& j) {
    std::vector<double> t(m);
    double inv_sqrt = 1.0 / std::sqrt(j["series"]["temperature"][0].get<double>());
    t[0] = j["series"]["temperature"][0].get<double>();
    const double nu = j["config"]["system"]["volume_fraction"].get<double>();
    for (size_t k = 1; k < m; ++k) {
      const double dt =
          j["series"]["time"][k].get<double>() - j["series"]["time"][k - 1].get<double>();
      inv_sqrt += 0.25 * dt *
                  (theory::cooling_rate(e, nu, 1.0, a2_mean[k - 1]) +
                   theory::cooling_rate(e, nu, 1.0, a2_mean[k]));
      t[k] = 1.0 / (inv_sqrt * inv_sqrt);
    }
    return t;
  };
  std::vector<std::vector<double>> predicted;
  for (const auto& j : runs) predicted.push_back(theory_temperature(j));
  // ln(T / T_theory) at every sample: its spread over the seeds is the statistical error.
  // Expected size (no allowance for anything else: a failure is a defect to find):
  //  * at a fixed number of collisions per particle c: a collision with normal relative speed
  //    g_n removes (1 - e^2) g_n^2 / 4 of the energy (3/2) N T, and the collision-weighted
  //    g_n^2 / (4T) is exponential (mean 1, variance 1), so after N c / 2 collisions
  //    var(ln T) = (N c / 2) ((1 - e^2) 4T / (6 N T))^2 = 2 c gamma^2 / N, gamma = (1 - e^2)/3;
  //  * Haff's law is compared at a fixed time, at which c itself fluctuates: N c / 2 is a
  //    count of events (variance its mean: var c = 2 c / N), and ln T moves by -gamma dc.
  //  Together var(ln T(t)) = 4 gamma^2 c / N (the feedback of a colder gas colliding less only
  //  lowers it). The mean over the seeds is within 4 of its standard errors sigma / sqrt(seeds),
  //  sigma the larger of that model and the seeds' own spread, at every sample.
  const double gamma = (1.0 - e * e) / 3.0;
  double decades = 0, worst = 0;
  for (size_t k = 1; k < m; ++k) {
    double mean = 0, sq = 0;
    for (size_t i = 0; i < runs.size(); ++i) {
      const double r =
          std::log(runs[i]["series"]["temperature"][k].get<double>() / predicted[i][k]);
      mean += r / seeds;
      sq += r * r;
    }
    const double sd = std::sqrt(std::max(0.0, (sq - seeds * mean * mean) / (seeds - 1)));
    const double c = j0["series"]["collisions_per_particle"][k].get<double>();
    const double sd_model = 2.0 * gamma * std::sqrt(c / double(n));
    const double tol = 4.0 * std::max(sd, sd_model) / std::sqrt(double(seeds));
    EXPECT_LT(std::abs(mean), tol)
        << "sample " << k << " c = " << c << " sd " << sd << " model " << sd_model;
    worst = std::max(worst, std::abs(mean) / tol);
    decades = std::log10(j0["series"]["temperature"][0].get<double>() /
                         j0["series"]["temperature"][k].get<double>());
  }
  std::cout << "Haff: largest |mean ln(T/T_theory)| / tolerance = " << worst << "\n";
  // The box is below L_c: the report says the run stayed homogeneous.
  for (const auto& j : runs) {
    EXPECT_TRUE(j["analysis"]["homogeneous"].get<bool>());
    EXPECT_TRUE(j["analysis"]["shear_departure_time"].is_null());
    EXPECT_LT(j["analysis"]["shear_growth_theory_per_collision"].get<double>(), 0.0);
  }
  EXPECT_EQ(last_log_line(first_dir).rfind("stayed homogeneous: followed Haff's law", 0), 0u)
      << last_log_line(first_dir);
  return decades;
}

// The scaled a2 of the MD runs, pooled over the seeds (mean and its standard error), and the
// DSMC of the scaling state at their e = 0.5 with `dsmc_data_sets` data sets (the DSMC's nu only
// sets its time unit).
// The MD's standard error: the seeds are independent runs, so the spread of their a2_scaling
// is the honest one. Each run's own a2_scaling_error is a blocking error over ~25 correlated
// samples (lag-1 correlation 0.35 at N = 5000), often without a plateau, so it is only a lower
// bound — used when a few seeds happen to spread less.
struct ScaledA2 {
  double md = 0, md_se = 0, dsmc = 0, dsmc_se = 0;
};
inline ScaledA2 scaled_a2_md_and_dsmc(const std::vector<nlohmann::json>& runs, int dsmc_data_sets) {
  ScaledA2 r;
  double var_runs = 0, sq = 0;
  const double seeds = double(runs.size());
  for (const auto& j : runs) {
    const double a2 = j["analysis"]["a2_scaling"].get<double>();
    r.md += a2 / seeds;
    sq += a2 * a2;
    var_runs += std::pow(j["analysis"]["a2_scaling_error"].get<double>(), 2) / (seeds * seeds);
  }
  const double var_spread = std::max(0.0, (sq - seeds * r.md * r.md) / (seeds - 1)) / seeds;
  r.md_se = std::sqrt(std::max(var_spread, var_runs));
  const Config dc =
      parse_config("", {"system.n_particles=100000", "system.volume_fraction=0.02",
                        "system.restitution=0.5", "forcing.kind=none", "run.protocol=cooling",
                        "run.equilibration=20", "run.data_sets=" + std::to_string(dsmc_data_sets),
                        "run.data_set_interval=5", "measure.correlations=false"});
  const dsmc::DsmcResult d = dsmc::simulate_dsmc(dc, {});
  r.dsmc = d.summary["sonine"]["a2"]["mean"].get<double>();
  r.dsmc_se = d.summary["dsmc"]["sonine_standard_error"]["a2"].get<double>();
  return r;
}

}  // namespace grangas::testing_cooling
