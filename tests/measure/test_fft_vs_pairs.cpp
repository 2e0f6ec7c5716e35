// The FFT long-range method against the plain pair loop on a small system.
#include <gtest/gtest.h>

#include <cmath>

#include "measure/pair_shells.hpp"
#include "measure/stats.hpp"
#include "measure/synthetic.hpp"
#include "measure/thermal.hpp"
#include "measure/velocity_correlation.hpp"

namespace grangas::measure {
namespace {

constexpr double kT5 = 6.87;  // Student t, 5 dof, two-sided 1e-3

// N = 8000, L = 27, a long-wave built-in correlation plus noise. For each of M = 6 data sets
// D_j = FFT value - pair-loop value on the same particles, for every shell from 3 sigma to
// L/2 - 1 sigma. Expected D: (taper - 1) x signal for the correlation (the taper multiplies the
// signal at |k| = 2 pi/L exactly), 0 for g(r). Bound: t std(D)/sqrt(M) per shell with
// t = 6.87, Student's t for M - 1 = 5 degrees of freedom at two-sided 1e-3 (std is estimated from
// only 6 sets, so a normal 4.5 would be too tight), and an
// absolute |mean D - expected| < 0.01 (1% of T, 1% in g) as the method's accuracy claim.
TEST(FftVsPairLoop, AgreeOnASmallSystem) {
  const std::size_t n = 8000;
  const double L = 27.0, a = 1.0, noise = 0.6;
  const int mode = 1, sets = 6;
  MeasureParams cfg;
  cfg.r_max = 0.5 * L - 1.0;
  cfg.exact_range = 4.0;
  cfg.threads = 2;
  CorrelationPass pass(cfg, L);
  ASSERT_NE(pass.grid(), nullptr);
  const Shells& sh = pass.shells();
  CurveStats dpar, dg;
  for (int d = 0; d < sets; ++d) {
    const Snapshot snap = test::wave_snapshot(n, L, mode, a, noise, 900 + d);
    const ThermalState th = thermal_state(snap.vel);
    std::vector<Vec3> pec;
    for (const auto& v : snap.vel) pec.push_back(v - th.mean_velocity);
    const CorrelationCurves c = pass.compute(snap.pos, pec, th.temperature);
    const PairShellSums ref = exact_pair_sums(snap.pos, pec, L, sh, sh.n, 2);
    std::vector<double> a1, a2;
    const double pd = double(n) * (n - 1) / (L * L * L);
    for (int j = pass.blend_begin(); j < sh.n; ++j) {
      a1.push_back(c.parallel_fft[j] - ref.par[j] / ref.pairs[j] / th.temperature);
      a2.push_back(c.g_fft[j] - 2 * ref.pairs[j] / (pd * sh.volume(j)));
    }
    dpar.add(a1);
    dg.add(a2);
  }
  const double k = 2 * std::numbers::pi * mode / L, sm = pass.grid()->smoothing();
  const double taper = std::exp(-0.5 * k * k * sm * sm);
  for (int j = pass.blend_begin(); j < sh.n; ++j) {
    const std::size_t i = j - pass.blend_begin();
    const double want = (taper - 1) * test::wave_correlation(sh.mid(j), L, mode, a, noise);
    const double ep = dpar.std_at(i) / std::sqrt(double(sets)),
                 eg = dg.std_at(i) / std::sqrt(double(sets));
    EXPECT_NEAR(dpar.mean_at(i), want, kT5 * ep) << "r = " << sh.mid(j);
    EXPECT_NEAR(dg.mean_at(i), 0.0, kT5 * eg) << "r = " << sh.mid(j);
    EXPECT_LT(std::abs(dpar.mean_at(i) - want), 0.01);
    EXPECT_LT(std::abs(dg.mean_at(i)), 0.01);
  }
}

}  // namespace
}  // namespace grangas::measure
