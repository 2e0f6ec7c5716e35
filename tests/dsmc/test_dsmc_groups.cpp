// tests/dsmc/test_dsmc_groups.cpp — the split into collision groups must not change the physics:
// one group, four equal groups and five uneven groups (819/820 particles) give the same a2 and
// T, cooling (scaled HCS, e = 0.5) and driven. With the old cyclic group offset (partners were
// index neighbours on a ring, so momentum and energy only diffused along it) the scaled HCS in
// 4 or 5 groups gave a2 = 0.007 and -0.055 against 0.050, and T 0.981, 0.988 against 0.975
// (this test failed on all six cooling comparisons); the driven case passed even then (its
// noise damps the ring's modes) and is kept as a guard.
//
// Tolerance: the runs differ only in the group split, so their trajectories are different
// samples of the same stationary state; treated as independent (if they are positively
// correlated the variance of the difference is only smaller), the difference of two means has
// standard error sqrt(se_a^2 + se_b^2) with se the runs' own blocking standard errors from
// summary.json (a2: over the data sets; T: blocked time average). 4 of them: a 6e-5 false
// alarm rate per comparison for Gaussian errors, deterministic for fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dsmc/simulate.hpp"
#include "io/config.hpp"

namespace grangas::dsmc {
namespace {

struct Measured {
  double a2, a2_se, t, t_se, momentum;
};

Measured run(bool cooling, int group_size, int threads) {
  std::vector<std::string> keys = {"system.n_particles=4096",
                                   "system.volume_fraction=0.02",
                                   "system.restitution=0.5",
                                   "run.equilibration=10",
                                   "run.data_sets=40",
                                   "run.data_set_interval=5",
                                   "measure.correlations=false",
                                   "run.seed=3",
                                   "dsmc.group_size=" + std::to_string(group_size),
                                   "dsmc.threads=" + std::to_string(threads)};
  if (cooling) {
    keys.push_back("forcing.kind=none");
    keys.push_back("run.protocol=cooling");
  }
  const nlohmann::json s = simulate_dsmc(parse_config("", keys)).summary;
  return {s["sonine"]["a2"]["mean"].get<double>(),
          s["dsmc"]["sonine_standard_error"]["a2"].get<double>(),
          s["temperature"]["mean"].get<double>(), s["temperature"]["se"].get<double>(),
          s["momentum_max_abs"].get<double>()};
}

void expect_same(const Measured& a, const Measured& b, const std::string& what) {
  EXPECT_NEAR(a.a2, b.a2, 4 * std::hypot(a.a2_se, b.a2_se)) << what;
  EXPECT_NEAR(a.t, b.t, 4 * std::hypot(a.t_se, b.t_se)) << what;
}

TEST(DsmcGroups, EvenAndUnevenSplitsGiveTheSameA2AndTemperature) {
  for (bool cooling : {true, false}) {
    const std::string kind = cooling ? "cooling: " : "driven: ";
    const Measured one = run(cooling, 4096, 1);
    const Measured four = run(cooling, 1024, 2);  // 4 x 1024
    const Measured five = run(cooling, 1000, 2);  // 5 groups of 819 / 820
    std::printf("%sa2 %.4f +- %.4f | %.4f +- %.4f | %.4f +- %.4f; T %.5f | %.5f | %.5f\n",
                kind.c_str(), one.a2, one.a2_se, four.a2, four.a2_se, five.a2, five.a2_se, one.t,
                four.t, five.t);
    // Scaled cooling keeps P = 0: rescaling about the origin amplified the rounding-level total
    // momentum (~1e-13 here) by exp(zeta t / 2) ~ 1e14 over these 210 tau (|P| = 0.075 and 0.10
    // measured with it; g_max and the candidate count grow with it). Rounding stays ~1e-12; 1e-8
    // separates the two.
    if (cooling) {
      EXPECT_LT(one.momentum, 1e-8);
      EXPECT_LT(five.momentum, 1e-8);
    }
    expect_same(one, four, kind + "1 group vs 4 equal groups");
    expect_same(one, five, kind + "1 group vs 5 uneven groups");
    expect_same(four, five, kind + "4 equal vs 5 uneven groups");
  }
}

// The shuffle that re-deals the groups is drawn serially: any thread count, same numbers.
TEST(DsmcGroups, ShuffledGroupsAreIndependentOfTheThreadCount) {
  const Measured a = run(true, 1000, 1), b = run(true, 1000, 2);
  EXPECT_EQ(a.a2, b.a2);
  EXPECT_EQ(a.t, b.t);
}

}  // namespace
}  // namespace grangas::dsmc
