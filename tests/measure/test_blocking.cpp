// The Flyvbjerg-Petersen blocking analysis (measure/blocking.hpp) on AR(1) series of known
// integrated autocorrelation time.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random.hpp"
#include "measure/blocking.hpp"

namespace grangas::measure {
namespace {

// x_t = phi x_{t-1} + sqrt(1 - phi^2) eps_t: stationary variance 1, rho(k) = phi^k, so the
// statistical inefficiency is g = (1 + phi) / (1 - phi), tau_int = g / 2, and the standard
// error of the mean of n values is sqrt(g / n) (up to O(1/n) terms).
std::vector<double> ar1(double phi, std::size_t n, uint64_t seed) {
  RandomStream rng(seed, Stream::Test, 0, 0);
  std::vector<double> x(n);
  double v = rng.normal();
  const double s = std::sqrt(1 - phi * phi);
  for (std::size_t t = 0; t < n; ++t) x[t] = v = phi * v + s * rng.normal();
  return x;
}

// The chosen level may still sit below the plateau by at most about twice the next level's
// uncertainty (the selection rule), so the tolerance is 3 se_err: one for the estimate's own
// noise beyond 2 sigma of it and two for that bias.
TEST(Blocking, Ar1StandardErrorWithinItsUncertainty) {
  for (double phi : {0.5, 0.8, 0.95}) {
    const std::size_t n = 1 << 16;
    const Blocking b = blocking(ar1(phi, n, 3));
    const double g = (1 + phi) / (1 - phi), se = std::sqrt(g / n);
    EXPECT_NEAR(b.se, se, 3 * b.se_err) << phi;
    EXPECT_NEAR(b.tau_int, g / 2, 3 * 2 * (g / 2) * b.se_err / b.se) << phi;  // tau ~ se^2
    EXPECT_TRUE(b.correlated) << phi;
    EXPECT_TRUE(b.converged) << phi;
    EXPECT_NEAR(b.std, 1.0, 0.05);
  }
}

// Independent values: level 0 is the plateau; se = std / sqrt(n).
TEST(Blocking, IndependentDataSetsAreNotCorrelated) {
  const Blocking b = blocking(ar1(0.0, 50, 5));
  EXPECT_FALSE(b.correlated);
  EXPECT_TRUE(b.converged);
  EXPECT_DOUBLE_EQ(b.se, b.se_naive);
  EXPECT_DOUBLE_EQ(b.tau_int, 0.5);
}

// Variance of the mean of n values of the AR(1) series above, exact at finite n.
double ar1_var_of_mean(double phi, std::size_t n) {
  const double m = double(n), g = (1 + phi) / (1 - phi);
  return (g - 2 * phi * (1 - std::pow(phi, m)) / (m * (1 - phi) * (1 - phi))) / m;
}

// The paper's M = 50 data sets with tau_int = 2 (phi = 0.6): too few blocks for the plateau
// rule (alone it reports tau_int ~ 0.55, se low by half); the lag-1 check must flag nearly
// every series and give the right se on average. Over 400 series the rms se is known to ~1.5 %
// (its square scatters by ~55 % per series); the AR(1) estimate itself is ~5 % high at this n.
TEST(Blocking, FiftyCorrelatedDataSetsAreFlaggedWithTheRightError) {
  const double phi = 0.6;
  const std::size_t n = 50, reps = 400;
  double se2 = 0;
  int flagged = 0;
  for (std::size_t k = 0; k < reps; ++k) {
    const Blocking b = blocking(ar1(phi, n, 100 + k));
    se2 += b.se * b.se;
    flagged += b.correlated;
    EXPECT_GE(b.se, b.se_naive);
  }
  EXPECT_GT(flagged, int(0.9 * reps));
  EXPECT_NEAR(std::sqrt(se2 / reps / ar1_var_of_mean(phi, n)), 1.0, 0.15);
}

// Independent data sets: the lag-1 test's false alarms are its one-sided 2.3 % (2/sqrt(n)),
// plus the plateau rule's few; over 2000 series of 50 the fraction is known to 0.35 %.
TEST(Blocking, IndependentDataSetsRarelyLookCorrelated) {
  const std::size_t n = 50, reps = 2000;
  int flagged = 0;
  double se2 = 0;
  for (std::size_t k = 0; k < reps; ++k) {
    const Blocking b = blocking(ar1(0.0, n, 5000 + k));
    flagged += b.correlated;
    se2 += b.se * b.se;
  }
  EXPECT_LT(double(flagged) / reps, 0.045);
  EXPECT_NEAR(std::sqrt(se2 / reps * n), 1.0, 0.05);
}

// tau_int ~ 100 data sets but only 64 of them: no plateau can be seen.
TEST(Blocking, TooShortForItsCorrelationIsNotConverged) {
  const Blocking b = blocking(ar1(0.99, 64, 7));
  EXPECT_FALSE(b.converged && !b.correlated);
  EXPECT_FALSE(blocking_warning("x", blocking_json(b)).empty());
}

TEST(Blocking, TooFewValues) {
  const Blocking b = blocking({1.0, NAN});
  EXPECT_EQ(b.n, 1u);
  EXPECT_FALSE(b.converged);
  EXPECT_TRUE(std::isnan(b.se));
}

}  // namespace
}  // namespace grangas::measure
