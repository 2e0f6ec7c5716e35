// Sampler: summary.json keys, accumulation over data sets, DSMC mode, input errors.
#include <gtest/gtest.h>

#include "measure/sampler.hpp"
#include "measure/synthetic.hpp"

namespace grangas::measure {
namespace {

TEST(Sampler, SummaryHasTheAgreedKeys) {
  MeasureParams cfg;
  cfg.r_max = 6;
  Sampler s(cfg, 20.0);
  for (int d = 0; d < 3; ++d) s.add(test::wave_snapshot(3000, 20.0, 1, 0.5, 1.0, 10 + d));
  const auto j = s.summary_json();
  EXPECT_EQ(j["data_sets"].get<int>(), 3);
  for (const char* key : {"sonine", "sonine_recursion"}) {
    ASSERT_TRUE(j.contains(key));
    EXPECT_EQ(j[key].size(), 5u);
    for (int k = 1; k <= 5; ++k) {
      const auto& a = j[key]["a" + std::to_string(k)];
      EXPECT_TRUE(a.contains("mean") && a.contains("std"));
    }
  }
  for (const char* key : {"beta", "beta_err", "window"}) EXPECT_TRUE(j["tail"].contains(key));
  for (const char* key :
       {"alpha", "alpha_err", "contact_pre", "contact_post", "first_shell_pre", "first_shell_post"})
    EXPECT_TRUE(j["correlation"].contains(key)) << key;
  EXPECT_FALSE(j["correlation"]["first_shell_pre"].is_null());
  EXPECT_TRUE(j["a1_check"]["ok"].get<bool>());
}

TEST(Sampler, MeanAndStdOverDataSets) {
  MeasureParams cfg;
  cfg.correlations = false;
  Sampler s(cfg, 1.0);
  for (double T : {1.0, 2.0, 3.0}) {
    Snapshot snap;
    snap.vel = test::maxwellian(1000, 5, 1.0);
    for (auto& v : snap.vel) v *= std::sqrt(T);  // same shape, T scaled exactly
    s.add(snap);
  }
  const double t0 = s.temperature().per_set()[0][0];
  EXPECT_NEAR(s.temperature().mean_at(0), 2 * t0, 1e-12);
  EXPECT_NEAR(s.temperature().std_at(0), t0, 1e-12);  // sample std of {1, 2, 3} t0
  EXPECT_NEAR(s.sonine().std_at(1), 0.0, 1e-12);      // scale-free: identical a_2
}

TEST(Sampler, DsmcModeNeedsNoPositions) {
  MeasureParams cfg;
  cfg.correlations = false;
  Sampler s(cfg, 5.0);
  Snapshot snap;
  snap.vel = test::maxwellian(2000, 1);
  s.add(snap);
  const auto j = s.summary_json();
  EXPECT_FALSE(j["correlation"]["enabled"].get<bool>());
  EXPECT_TRUE(j["correlation"]["alpha"].is_null());
}

TEST(Sampler, RejectsBadInput) {
  MeasureParams cfg;
  cfg.r_max = 4;
  Sampler s(cfg, 10.0);
  Snapshot snap;
  snap.vel = test::maxwellian(100, 1);
  EXPECT_THROW(s.add(snap), std::invalid_argument);  // correlations without positions
  snap.pos = test::random_positions(100, 10.0, 1);
  snap.box_length = 11.0;
  EXPECT_THROW(s.add(snap), std::invalid_argument);  // another box
  EXPECT_THROW(s.add(Snapshot{}), std::invalid_argument);
}

}  // namespace
}  // namespace grangas::measure
