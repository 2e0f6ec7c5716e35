// Tail exponent fit (Fig. 9): recovers beta of a synthetic c^2 exp(-A c^beta) sample.
#include <gtest/gtest.h>

#include "measure/sampler.hpp"
#include "measure/speed_distribution.hpp"
#include "measure/synthetic.hpp"
#include "measure/tail_fit.hpp"

namespace grangas::measure {
namespace {

TailFit fit_sample(double A, double beta, uint64_t seed, double lo, double hi) {
  const auto c = test::stretched_speeds(2000000, A, beta, seed);
  std::vector<double> c2;
  for (double x : c) c2.push_back(x * x);
  const SpeedBins bins(0.1, 8.0);
  const SpeedHistogram h = histogram_speeds(c2, bins);
  return fit_tail(bins.edges(), h.counts, lo, hi);
}

// 4 sigma with sigma the fit's own error: the Poisson likelihood is exact for a multinomial
// sample with this many bins, so the error bar must cover the truth.
TEST(TailFit, RecoversThreeHalves) {
  const TailFit t = fit_sample(1.2, 1.5, 31, 2.0, 5.0);
  ASSERT_TRUE(t.ok);
  EXPECT_NEAR(t.beta, 1.5, 4 * t.beta_err);
  EXPECT_LT(t.beta_err, 0.05);
  EXPECT_LT(t.chi2_dof, 2.0);
}

TEST(TailFit, RecoversTwo) {
  const TailFit t = fit_sample(1.0, 2.0, 32, 1.5, 3.5);
  ASSERT_TRUE(t.ok);
  EXPECT_NEAR(t.beta, 2.0, 4 * t.beta_err);
  EXPECT_NEAR(t.A, 1.0, 4 * t.A_err);
}

// Through the Sampler: a Maxwellian's f~ tail has beta = 2 (c is scaled by its own T).
TEST(TailFit, MaxwellianThroughSamplerGivesTwo) {
  MeasureParams cfg;
  cfg.correlations = false;
  Sampler s(cfg, 10.0);
  for (int d = 0; d < 4; ++d) {
    Snapshot snap;
    snap.vel = test::maxwellian(250000, 40 + d);
    s.add(snap);
  }
  const auto j = s.summary_json();
  EXPECT_NEAR(j["tail"]["beta"].get<double>(), 2.0, 4 * j["tail"]["beta_err"].get<double>());
}

TEST(TailFit, TooFewBinsIsNotOk) {
  EXPECT_FALSE(fit_tail({0, 1, 2, 3}, {5, 3, 1}, 0, 3).ok);
}

}  // namespace
}  // namespace grangas::measure
