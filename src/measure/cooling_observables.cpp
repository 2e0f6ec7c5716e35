// measure/cooling_observables.cpp — one snapshot's free-cooling observables (see the header).
#include "measure/cooling_observables.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include "measure/fourier_modes.hpp"

namespace grangas::measure {

CoolingObservables cooling_observables(const Snapshot& snap) {
  CoolingObservables o;
  const std::size_t n = snap.vel.size();
  if (n == 0) return o;
  const double inv_n = 1.0 / double(n);
  Vec3 mean{0, 0, 0};
  for (const Vec3& v : snap.vel) mean += v;
  mean *= inv_n;
  double s2 = 0, s4 = 0, s6 = 0;
  for (const Vec3& v : snap.vel) {
    const double w2 = norm2(v - mean);
    s2 += w2;
    s4 += w2 * w2;
    s6 += w2 * w2 * w2;
  }
  o.temperature = s2 * inv_n / 3.0;
  const double two_t = 2.0 * o.temperature;
  const double c4 = s4 * inv_n / (two_t * two_t), c6 = s6 * inv_n / (two_t * two_t * two_t);
  o.a2 = c4 / 3.75 - 1.0;
  o.a3 = 1.0 + 3.0 * o.a2 - c6 / 13.125;

  // Fourier modes at k = 2 pi / L along each axis a: momentum j_b(k_a) and density rho(k_a).
  double shear = 0, longitudinal = 0, density = 0;
  for (int a = 0; a < 3; ++a) {
    std::array<int, 3> axis{0, 0, 0};
    axis[a] = 1;
    const FourierMode m = fourier_mode(snap.pos, snap.vel, mean, snap.box_length, axis);
    for (int b = 0; b < 3; ++b) (b == a ? longitudinal : shear) += std::norm(m.momentum[b]);
    density += std::norm(m.density);
  }
  o.shear_temperature = shear * inv_n / 6.0;
  o.longitudinal_temperature = longitudinal * inv_n / 3.0;
  o.density_mode = density * inv_n / 3.0;

  // Coarse grid with at least ~20 particles per cell on average (Poisson contrast ~ 1 + 4/sqrt(20)
  // at most for a homogeneous gas of a few hundred cells); clusters raise the densest cell.
  const int m = std::max(1, int(std::floor(std::cbrt(double(n) / 20.0))));
  std::vector<int> count(std::size_t(m) * m * m, 0);
  const double w = snap.box_length / m;
  for (const Vec3& r : snap.pos) {
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(int(r[a] / w), 0, m - 1);
    ++count[(std::size_t(c[0]) * m + c[1]) * m + c[2]];
  }
  o.coarse_cells = m;
  o.density_contrast =
      double(*std::max_element(count.begin(), count.end())) * double(count.size()) * inv_n;
  return o;
}

}  // namespace grangas::measure
