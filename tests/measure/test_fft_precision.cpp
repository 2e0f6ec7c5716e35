// The FFT grid in single precision (the default) against double precision on one snapshot.
#include <gtest/gtest.h>

#include <cmath>

#include "measure/fft_grid.hpp"
#include "measure/synthetic.hpp"

namespace grangas::measure {
namespace {

// N = 20,000 spheres (a long-wave correlation plus noise) in L = 36 on the default spacing 0.4:
// G = 90. A float transform's error per mode is about eps_f log2(G^3) rms|F| with
// eps_f = 6e-8, log2(G^3) = 19.5 and rms|F| = sqrt(sum_x f^2) (Parseval) <= sqrt(N q^2) for
// charges q: ~1e-6 sqrt(N) q, so |F|^2 of one mode moves by ~2e-6 N q^2 and a bin of M modes
// by that sqrt(M) (independent errors) or M (all alike) times. The bound below is 1e-4 N q^2
// per mode of the bin (q^2 = 1 for the density, sum |v|^2 / N for the momenta; times the
// largest taper/window^2 weight, below 2 here): 50 times the estimate, and still a thousand
// times below what a wrong transform (e.g. a double plan run on float storage) would give.
TEST(FftPrecision, SingleAgreesWithDoublePerBin) {
  const std::size_t n = 20000;
  const double L = 36.0;
  const Snapshot snap = test::wave_snapshot(n, L, 1, 1.0, 0.6, 4242);
  std::vector<Vec3> pec = snap.vel;
  Vec3 mean{0, 0, 0};
  for (const Vec3& v : pec) mean += v;
  mean = (1.0 / double(n)) * mean;
  double v2 = 0;
  for (Vec3& v : pec) v -= mean, v2 += norm2(v);
  FftGrid single(L, 0.4, 2, FftGrid::Precision::Single);
  FftGrid dbl(L, 0.4, 2, FftGrid::Precision::Double);
  ASSERT_EQ(single.grid(), 90);
  const PairSpectra a = single.spectra(snap.pos, pec), b = dbl.spectra(snap.pos, pec);
  ASSERT_EQ(a.modes, b.modes);
  const double per_mode_nn = 1e-4 * double(n) * 2.0, per_mode_v = 1e-4 * v2 * 2.0;
  double worst = 0;
  for (std::size_t m = 1; m < a.modes.size(); ++m) {
    if (a.modes[m] == 0) continue;
    EXPECT_LE(std::abs(a.nn[m] - b.nn[m]), per_mode_nn * a.modes[m]) << "m^2 = " << m;
    EXPECT_LE(std::abs(a.tr[m] - b.tr[m]), per_mode_v * a.modes[m]) << "m^2 = " << m;
    EXPECT_LE(std::abs(a.kck[m] - b.kck[m]), per_mode_v * a.modes[m]) << "m^2 = " << m;
    worst = std::max(worst, std::abs(a.nn[m] - b.nn[m]) / (double(n) * a.modes[m]));
  }
  // The two differ at all (the single path is taken), and by far less than the bound.
  EXPECT_GT(worst, 0.0);
  RecordProperty("worst_nn_per_mode_over_N", std::to_string(worst));
  std::printf("worst |nn_single - nn_double| per mode / N = %.3g\n", worst);
}

}  // namespace
}  // namespace grangas::measure
