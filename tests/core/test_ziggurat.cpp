// tests/core/test_ziggurat.cpp — core/ziggurat.hpp draws N(0,1): moments to 6th order, the tail
// mass beyond 3 and 4 standard deviations against erfc, a chi-square of the histogram, no lag-1
// correlation, and it is a pure function of the stream (the MD kicks and the DSMC rely on it).
//
// Every tolerance is 5 standard errors of the estimator for n independent N(0,1) draws (the
// variance of each estimator is written next to it), so a correct sampler fails with
// probability ~1e-6 per check, while a bias of a few standard errors is caught.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random.hpp"
#include "core/ziggurat.hpp"

namespace grangas {
namespace {

constexpr int kN = 4'000'000;

std::vector<double> draws(uint64_t seed) {
  std::vector<double> x(kN);
  // One stream per 1000 draws, as the callers use it (a short stream per pair / particle).
  for (int b = 0; b < kN / 1000; ++b) {
    RandomStream rng(seed, Stream::Test, uint64_t(b), 0);
    for (int i = 0; i < 1000; ++i) x[size_t(b) * 1000 + size_t(i)] = normal_ziggurat(rng);
  }
  return x;
}

double phi(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}  // the normal CDF

TEST(Ziggurat, MomentsAreThoseOfAStandardNormal) {
  const std::vector<double> x = draws(11);
  double m[7] = {0, 0, 0, 0, 0, 0, 0};
  for (double v : x) {
    double p = 1;
    for (int k = 1; k <= 6; ++k) m[k] += (p *= v);
  }
  // E x^k and Var x^k = E x^2k - (E x^k)^2 for N(0,1): E x^{2j} = (2j-1)!!.
  const double mean[7] = {0, 0, 1, 0, 3, 0, 15};
  const double var[7] = {0, 1, 3 - 1, 15, 105 - 9, 945, 10395 - 225};
  for (int k = 1; k <= 6; ++k) {
    const double se = std::sqrt(var[k] / kN);
    EXPECT_NEAR(m[k] / kN, mean[k], 5 * se) << "moment " << k;
  }
}

TEST(Ziggurat, TailMassMatchesErfc) {
  const std::vector<double> x = draws(12);
  for (double c : {3.0, 4.0}) {
    double beyond = 0;
    for (double v : x) beyond += std::fabs(v) > c;
    const double p = std::erfc(c / std::sqrt(2.0));  // P(|x| > c): 2.70e-3 at 3, 6.33e-5 at 4
    const double se = std::sqrt(p * (1 - p) / kN);   // binomial
    EXPECT_NEAR(beyond / kN, p, 5 * se) << "beyond " << c << " sigma";
  }
  // The draws beyond R = 3.44 come from the tail algorithm; they must reach on past 4.5.
  double far = 0;
  for (double v : x) far += std::fabs(v) > 4.5;
  const double p45 = std::erfc(4.5 / std::sqrt(2.0)) * kN;  // 27 expected
  EXPECT_NEAR(far, p45, 5 * std::sqrt(p45));
}

TEST(Ziggurat, HistogramPassesChiSquare) {
  const std::vector<double> x = draws(13);
  // 90 bins of width 0.1 on [-4.5, 4.5) and the two tails: every bin expects >= 27 counts.
  constexpr int kBins = 90;
  std::vector<double> count(kBins + 2, 0.0);
  for (double v : x) {
    const int b = v < -4.5   ? 0
                  : v >= 4.5 ? kBins + 1
                             : 1 + std::min(kBins - 1, int((v + 4.5) / 0.1));
    count[size_t(b)] += 1;
  }
  double chi2 = 0;
  for (int b = 0; b < kBins + 2; ++b) {
    const double lo = b == 0 ? -INFINITY : -4.5 + 0.1 * (b - 1);
    const double hi = b == kBins + 1 ? INFINITY : -4.5 + 0.1 * b;
    const double e = kN * ((std::isinf(hi) ? 1.0 : phi(hi)) - (std::isinf(lo) ? 0.0 : phi(lo)));
    chi2 += (count[size_t(b)] - e) * (count[size_t(b)] - e) / e;
  }
  // chi^2 with dof = 91 has mean 91 and std sqrt(182) = 13.5; 91 + 5*13.5 = 158 is beyond the
  // 1e-5 quantile (the chi^2 tail is heavier than a Gaussian's: P(chi2_91 > 158) ~ 1e-5).
  const double dof = kBins + 1;
  EXPECT_LT(chi2, dof + 5 * std::sqrt(2 * dof));
  EXPECT_GT(chi2, dof - 5 * std::sqrt(2 * dof));  // too good a fit would mean a non-random stream
}

TEST(Ziggurat, ConsecutiveDrawsAreUncorrelated) {
  const std::vector<double> x = draws(14);
  double c = 0, c2 = 0;  // lag-1 product and that of |x| (layer/value coupling shows in |x|)
  const double mabs = std::sqrt(2.0 / M_PI);
  for (size_t i = 1; i < x.size(); ++i) {
    c += x[i] * x[i - 1];
    c2 += (std::fabs(x[i]) - mabs) * (std::fabs(x[i - 1]) - mabs);
  }
  const double se = 1.0 / std::sqrt(double(kN));  // Var(x y) = 1
  EXPECT_NEAR(c / kN, 0.0, 5 * se);
  const double var_abs = 1.0 - 2.0 / M_PI;  // Var |x|
  EXPECT_NEAR(c2 / kN, 0.0, 5 * se * var_abs);
}

TEST(Ziggurat, IsAPureFunctionOfTheStream) {
  RandomStream a(5, Stream::Test, 3, 9), b(5, Stream::Test, 3, 9);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(normal_ziggurat(a), normal_ziggurat(b));
  const Ziggurat own;  // a separately built table set gives the same numbers
  RandomStream c(5, Stream::Test, 3, 9), d(5, Stream::Test, 3, 9);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(own(c), normal_ziggurat(d));
}

}  // namespace
}  // namespace grangas
