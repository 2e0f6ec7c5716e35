// Velocity correlations (Eq. 25): zero for independent velocities, and a built-in correlation
// recovered, by the exact short-range pair loop and by the FFT long-range method alike.
#include <gtest/gtest.h>

#include <cmath>

#include "measure/sampler.hpp"
#include "measure/synthetic.hpp"
#include "measure/velocity_correlation.hpp"

namespace grangas::measure {
namespace {

MeasureParams corr_config(double r_max) {
  MeasureParams c;
  c.r_max = r_max;
  c.exact_range = 4.0;
  c.threads = 2;
  return c;
}

// Independent Gaussian velocities at uniform random positions. For iid parallel components the
// products of distinct pairs are uncorrelated with variance T^2, also when restricted to
// approaching or separating pairs (swap symmetry), so a shell with n unordered pairs has
// sigma = 1/sqrt(n) in units of T; the FFT shells are smoothed and have less. 4.5 sigma per
// shell (two-sided 7e-6, ~600 checks). The -1/N bias from subtracting <v> is negligible.
TEST(Correlation, IndependentVelocitiesAreUncorrelatedAtEveryR) {
  const std::size_t n = 20000;
  const double L = 36.8;
  Snapshot snap;
  snap.box_length = L;
  snap.pos = test::random_positions(n, L, 3);
  snap.vel = test::maxwellian(n, 4);
  Sampler s(corr_config(15.0), L);
  s.add(snap);
  const CorrelationPass& cp = *s.correlation_pass();
  const Shells& sh = cp.shells();
  const auto par = s.parallel().mean(), g = s.pair_distribution().mean();
  const auto pre = s.pre().mean(), post = s.post().mean();
  const double pair_density = double(n) * (n - 1) / (2 * L * L * L);
  double z2 = 0;
  for (int j = 0; j < sh.n; ++j) {
    const double pairs = pair_density * sh.volume(j);  // expected unordered pairs
    const double sigma = 1 / std::sqrt(pairs);
    EXPECT_LE(std::abs(par[j]), 4.5 * sigma) << "shell " << j;
    EXPECT_LE(std::abs(g[j] - 1), 4.5 * sigma) << "shell " << j;  // Poisson: sd(g) = 1/sqrt(n)
    if (j < cp.exact_shells()) {
      EXPECT_LE(std::abs(pre[j]), 4.5 * std::sqrt(2.0) * sigma) << "shell " << j;
      EXPECT_LE(std::abs(post[j]), 4.5 * std::sqrt(2.0) * sigma) << "shell " << j;
      z2 += par[j] * par[j] / (sigma * sigma);
    }
  }
  // The exact shells' errors are of the size claimed: mean z^2 = 1 +- 4 sqrt(2/n_exact).
  const int ne = cp.exact_shells();
  EXPECT_NEAR(z2 / ne, 1.0, 4 * std::sqrt(2.0 / ne));
}

// v = sum_m a e_m cos(k x_m + phi_m) + noise (synthetic.hpp) has a known <v1|| v2||>(r)/T.
// M = 6 independent data sets; error = std / sqrt(M), bound 6.87 errors per shell (Student t,
// 5 dof, two-sided 1e-3: std comes from only 6 sets). FFT shells carry the
// Gaussian taper exactly: the signal sits at |k| = 2 pi / L, where it is multiplied by
// exp(-k^2 s^2 / 2); blended shells by the blend of 1 and that factor.
TEST(Correlation, BuiltInCorrelationIsRecovered) {
  const std::size_t n = 20000;
  const double L = 36.8, a = 1.0, noise = 0.6;
  const int mode = 1, sets = 6;
  Sampler s(corr_config(18.0), L);
  for (int d = 0; d < sets; ++d) s.add(test::wave_snapshot(n, L, mode, a, noise, 50 + d));
  const CorrelationPass& cp = *s.correlation_pass();
  const Shells& sh = cp.shells();
  const double k = 2 * std::numbers::pi * mode / L, sm = cp.grid()->smoothing();
  const double taper = std::exp(-0.5 * k * k * sm * sm);
  const auto mean = s.parallel().mean(), sd = s.parallel().std();
  for (int j = 0; j < sh.n; ++j) {
    double factor = 1;
    if (j >= cp.exact_shells()) {
      factor = taper;
    } else if (j >= cp.blend_begin()) {
      const double w = (j - cp.blend_begin() + 0.5) / (cp.exact_shells() - cp.blend_begin());
      factor = 1 - w + w * taper;
    }
    const double want = factor * test::wave_correlation(sh.mid(j), L, mode, a, noise);
    EXPECT_NEAR(mean[j], want, 6.87 * sd[j] / std::sqrt(double(sets))) << "r = " << sh.mid(j);
  }
}

// Pre- and post-collisional pairs partition the shell (r12.v12 = 0 has measure zero).
TEST(Correlation, PreAndPostPartitionTheExactShells) {
  const double L = 30;
  MeasureParams cfg = corr_config(3.0);  // all shells exact
  Sampler s(cfg, L);
  s.add(test::wave_snapshot(15000, L, 2, 1.0, 0.5, 77));
  ASSERT_EQ(s.correlation_pass()->grid(), nullptr);
  const auto all = s.parallel().mean(), pre = s.pre().mean(), post = s.post().mean();
  const auto& fr = s.results().curves;
  std::vector<double> frac;
  for (const auto& c : fr)
    if (c.name == "pre_fraction") frac = c.mean;
  ASSERT_EQ(frac.size(), all.size());
  for (std::size_t j = 0; j < all.size(); ++j)
    EXPECT_NEAR(frac[j] * pre[j] + (1 - frac[j]) * post[j], all[j], 1e-12);
}

}  // namespace
}  // namespace grangas::measure
