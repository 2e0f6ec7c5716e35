// measure/fourier_modes.cpp — Fourier modes of a snapshot (see the header).
#include "measure/fourier_modes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace grangas::measure {

FourierMode fourier_mode(const std::vector<Vec3>& pos, const std::vector<Vec3>& vel,
                         const Vec3& mean_velocity, double box_length,
                         const std::array<int, 3>& n) {
  // For n along an axis, n.r is that coordinate exactly, so an axis mode is the plain sum.
  const double k = 2.0 * std::numbers::pi / box_length;
  FourierMode m{0.0, {0.0, 0.0, 0.0}};
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const double nr =
        double(n[0]) * pos[i][0] + double(n[1]) * pos[i][1] + double(n[2]) * pos[i][2];
    const std::complex<double> ph = std::polar(1.0, -k * nr);
    m.density += ph;
    const Vec3 v = vel[i] - mean_velocity;
    for (int b = 0; b < 3; ++b) m.momentum[b] += v[b] * ph;
  }
  return m;
}

ModeEnergy mode_energy(const std::vector<Vec3>& pos, const std::vector<Vec3>& vel,
                       double box_length, const std::array<int, 3>& n) {
  if (pos.size() != vel.size()) throw std::invalid_argument("positions and velocities differ");
  const double n2 = double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2];
  if (n2 == 0 || vel.empty()) throw std::invalid_argument("the mode needs n != 0 and particles");
  Vec3 mean{0, 0, 0};
  for (const Vec3& v : vel) mean += v;
  mean *= 1.0 / double(vel.size());
  double s2 = 0;
  for (const Vec3& v : vel) s2 += norm2(v - mean);
  const double nt = s2 / 3.0;  // N T
  const FourierMode m = fourier_mode(pos, vel, mean, box_length, n);
  const double len = std::sqrt(n2);
  std::complex<double> jl = 0;
  double j2 = 0;
  for (int b = 0; b < 3; ++b) {
    jl += m.momentum[b] * (double(n[b]) / len);
    j2 += std::norm(m.momentum[b]);
  }
  return {std::norm(jl) / nt, (j2 - std::norm(jl)) / (2.0 * nt)};
}

}  // namespace grangas::measure
