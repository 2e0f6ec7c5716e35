// Speed distribution: exact MB bin integrals, f(c) normalisation (Eq. 22), g(c) = 0 (Eq. 18).
#include <gtest/gtest.h>

#include <cmath>

#include "measure/sampler.hpp"
#include "measure/speed_distribution.hpp"
#include "measure/synthetic.hpp"

namespace grangas::measure {
namespace {

TEST(SpeedDistribution, MbBinProbabilityIsTheExactIntegral) {
  double total = 0;
  for (int k = 0; k < 100; ++k) total += mb_bin_probability(0.1 * k, 0.1 * (k + 1));
  EXPECT_NEAR(total, 1.0, 1e-14);
  // Against Simpson on one tail bin: relative accuracy must survive erf(c) -> 1.
  const double c0 = 5.0, c1 = 5.1;
  double s = 0;
  const int n = 1000;
  for (int i = 0; i <= n; ++i) {
    const double c = c0 + (c1 - c0) * i / n;
    s += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * 4 / std::sqrt(std::numbers::pi) * c * c *
         std::exp(-c * c);
  }
  s *= (c1 - c0) / n / 3;
  EXPECT_NEAR(mb_bin_probability(c0, c1) / s, 1.0, 1e-9);
}

// Maxwellian sample: g(c) = 0 within the counting error in every bin with data. One data set of
// N = 10^6. Bins with E >= 20 expected counts: |g| <= 4.5 sqrt(1/E + t^2), t^2 = (dlnP/dlnc)^2
// var(ln c) the shift of the bin from the sampled T (var(ln T) = 2/(3N), ln c moves by -ln T/2).
// Sparser bins: exact Poisson two-sided tail probability of the observed count >= 1e-6.
TEST(SpeedDistribution, MaxwellianHasZeroDeviationInEveryBin) {
  MeasureParams cfg;
  cfg.correlations = false;
  Sampler s(cfg, 10.0);
  Snapshot snap;
  const std::size_t n = 1000000;
  snap.vel = test::maxwellian(n, 7, 1.3);
  s.add(snap);
  const SpeedBins& b = s.speed_bins();
  const auto g = s.g().mean();
  const auto f = s.f().mean();
  double norm = 0;
  for (int k = 0; k < b.n; ++k) norm += f[k] * b.dc;
  EXPECT_NEAR(norm, 1.0, 1e-6);  // Eq. 22 (mass beyond c = 6 is ~1e-15)
  int checked = 0;
  for (int k = 0; k < b.n; ++k) {
    const double count = s.pooled_counts()[k];
    if (count == 0) continue;
    const double E = n * mb_bin_probability(b.lo(k), b.hi(k));
    if (E >= 20) {
      const double c = b.mid(k), dlnp = 2 - 2 * c * c;
      const double t2 = dlnp * dlnp * 0.25 * 2.0 / (3.0 * n);
      EXPECT_LE(std::abs(g[k]), 4.5 * std::sqrt(1 / E + t2)) << "bin " << k;
    } else {
      // Poisson tail: P(X >= count) if above E, P(X <= count) if below.
      double p = 0, term = std::exp(-E);
      for (int i = 0; i < 200; ++i, term *= E / i) {
        if ((count >= E && i >= count) || (count < E && i <= count)) p += term;
      }
      EXPECT_GE(p, 1e-6) << "bin " << k << " count " << count << " expected " << E;
    }
    ++checked;
  }
  EXPECT_GE(checked, 40);  // N = 10^6 reaches c ~ 4.1
}

}  // namespace
}  // namespace grangas::measure
