// Sonine coefficients: Eq. 21 / B5 (derivation check) and Eq. 20, on exact moments and samples.
#include <gtest/gtest.h>

#include <cmath>

#include "measure/sampler.hpp"
#include "measure/sonine.hpp"
#include "measure/synthetic.hpp"

namespace grangas::measure {
namespace {

MeasureParams no_correlations() {
  MeasureParams c;
  c.correlations = false;
  return c;
}

// Moments <c^2k> of f_MB [1 + sum_j a_j S_j] by direct quadrature (Simpson, c in [0, 12]).
double moment_by_quadrature(int k, const std::vector<double>& a) {
  const int n = 24000;
  const double h = 12.0 / n;
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double c = i * h, x = c * c;
    double g = 1;
    for (std::size_t j = 0; j < a.size(); ++j) g += a[j] * theory::sonine(int(j) + 1, x);
    const double f = 4 / std::sqrt(std::numbers::pi) * x * std::exp(-x) * g * std::pow(x, k);
    s += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
  }
  return s * h / 3;
}

// The derivation behind Eq. 21: the moments of a known expansion (by quadrature, independent of
// Eq. B2-B4) must give the coefficients back through the recursion. Quadrature error ~1e-12.
TEST(Sonine, RecursionInvertsTheMomentsOfAKnownExpansion) {
  const std::vector<double> a = {0.0, 0.1, -0.02, 0.01, 0.003};
  std::vector<double> m(6);
  for (int k = 0; k <= 5; ++k) m[k] = moment_by_quadrature(k, a);
  const std::vector<double> got = sonine_from_moments(m, 5);
  for (int k = 1; k <= 5; ++k) EXPECT_NEAR(got[k - 1], a[k - 1], 1e-9) << "a_" << k;
  EXPECT_NEAR(m[2], mb_moment(2) * (1 + a[1]), 1e-9);  // Eq. B4, k = 2: <c^4> = 15/4 (1 + a2)
}

// Per data set Eq. 20 and Eq. 21 are linear in the same sample moments: equal to rounding.
TEST(Sonine, OrthogonalityAndRecursionAgreePerDataSet) {
  const auto v = test::sonine_velocities(20000, 0.1, -0.02, 11);
  std::vector<double> c2;
  for (const auto& x : v) c2.push_back(norm2(x));
  const SonineEstimate e = sonine_coefficients(c2, 5);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(e.orthogonality[k], e.recursion[k], 1e-9);
}

// Recovers a2, a3 from samples of f_MB (1 + a2 S2 + a3 S3). Error bar: std over M = 20 data
// sets / sqrt(M) (the sampling error of the mean, which includes the effect of estimating <v>
// and T per data set); 4 sigma bounds (two-sided 6e-5 each).
TEST(Sonine, RecoversBuiltInCoefficientsByBothFormulas) {
  const double a2 = 0.1, a3 = -0.02;
  Sampler s(no_correlations(), 10.0);
  for (int d = 0; d < 20; ++d) {
    Snapshot snap;
    snap.box_length = 10.0;
    snap.vel = test::sonine_velocities(40000, a2, a3, 100 + d);
    s.add(snap);
  }
  const double want[5] = {0, a2, a3, 0, 0};
  for (const CurveStats* st : {&s.sonine(), &s.sonine_recursion()}) {
    for (int k = 2; k <= 5; ++k) {
      const double err = st->std_at(k - 1) / std::sqrt(20.0);
      EXPECT_NEAR(st->mean_at(k - 1), want[k - 1], 4 * err) << "a_" << k;
    }
    EXPECT_LT(std::abs(st->mean_at(0)), 1e-12);  // a_1 = 0 by construction of T (Eq. 6)
  }
  EXPECT_TRUE(s.summary_json()["a1_check"]["ok"].get<bool>());
}

TEST(Sonine, MaxwellianHasAllCoefficientsZero) {
  Sampler s(no_correlations(), 10.0);
  for (int d = 0; d < 20; ++d) {
    Snapshot snap;
    snap.vel = test::maxwellian(40000, 200 + d, 2.0);
    s.add(snap);
  }
  for (int k = 1; k <= 5; ++k) {
    const double err = std::max(s.sonine().std_at(k - 1) / std::sqrt(20.0), 1e-14);
    EXPECT_NEAR(s.sonine().mean_at(k - 1), 0.0, 4 * err) << "a_" << k;
    EXPECT_NEAR(s.sonine_recursion().mean_at(k - 1), 0.0, 4 * err) << "a_" << k;
  }
}

}  // namespace
}  // namespace grangas::measure
