// The lattice start (Sec. II): a partly filled lattice must still be uniform on the box's
// scale. A slab short of particles seeds sound and heat modes at k = 2 pi / L that outlive the
// equilibration of the paper's 105 sigma box (seen as a2 != 0 in an elastic gas at N = 477,500).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/initial_state.hpp"

namespace grangas {
namespace {

struct Start {
  uint32_t n;
  double box;
};

// The paper's smallest and largest N in its box, the quick set's N, and an exactly full lattice.
constexpr std::array kStarts{Start{477500, 105.3}, Start{95495, 105.3}, Start{8000, 27.2},
                             Start{4000, 20.0}};

// The density modes rho_k = sum_j exp(i k x_j) of the box's longest wavelengths must be no
// larger than an ideal gas's typical sqrt(N) (an equilibrium fluid at these densities has
// S(k -> 0) < 1, so it is smaller still). Filling the sites in order gave |rho_k| / sqrt(N) of
// about 31 at N = 477,500.
TEST(LatticeStart, LongestDensityModesAreBelowIdealGasNoise) {
  for (const auto& s : kStarts) {
    const auto pos = lattice_positions(s.n, s.box);
    ASSERT_EQ(pos.size(), s.n);
    for (int ax = 0; ax < 3; ++ax)
      for (int mode = 1; mode <= 3; ++mode) {
        const double k = 2 * M_PI * mode / s.box;
        double re = 0, im = 0;
        for (const auto& p : pos) {
          re += std::cos(k * p[ax]);
          im += std::sin(k * p[ax]);
        }
        EXPECT_LT(std::hypot(re, im), std::sqrt(double(s.n)))
            << "N = " << s.n << ", axis " << ax << ", mode " << mode;
      }
  }
}

TEST(LatticeStart, NoTwoSpheresOverlap) {
  for (const auto& s : kStarts) {
    const auto pos = lattice_positions(s.n, s.box);
    uint32_t m = 1;
    while (4ull * m * m * m < s.n) ++m;
    // Nearest fcc neighbours are a / sqrt(2) apart; check every pair of a sample against all.
    const double nn = s.box / m / std::sqrt(2.0);
    for (size_t i = 0; i < pos.size(); i += pos.size() / 50 + 1)
      for (size_t j = 0; j < pos.size(); ++j) {
        if (i == j) continue;
        double d2 = 0;
        for (int ax = 0; ax < 3; ++ax) {
          double d = std::fabs(pos[i][ax] - pos[j][ax]);
          d = std::min(d, s.box - d);
          d2 += d * d;
        }
        ASSERT_GE(std::sqrt(d2), std::min(1.0, nn) * (1 - 1e-12)) << "pair " << i << ", " << j;
      }
  }
}

}  // namespace
}  // namespace grangas
