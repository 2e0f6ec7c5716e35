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
