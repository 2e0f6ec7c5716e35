#include "engine/initial_state.hpp"

#include <cmath>
#include <stdexcept>

#include "core/random.hpp"

namespace grangas {

std::vector<Vec3> lattice_positions(uint32_t n, double box_length, double diameter) {
  uint32_t m = 1;
  while (4ull * m * m * m < n) ++m;
  const double a = box_length / m;  // cubic cell of the fcc lattice, 4 sites each
  if (a / std::sqrt(2.0) < diameter)
    throw std::invalid_argument("lattice_positions: spheres do not fit on an fcc lattice");
  static constexpr double kBasis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  // N of the S = 4 m^3 sites, evenly strided over the sites in (z, y, x, basis) order, so the
  // vacancies are spread over the whole box. Filling the sites in order instead leaves a slab
  // short of particles (at N = 477,500 a 25 % deficit over a fifth of the box), whose
  // long-wavelength sound and heat modes outlive any practical equilibration in a 105 sigma box.
  const uint64_t sites = 4ull * m * m * m;
  std::vector<Vec3> pos;
  pos.reserve(n);
  for (uint64_t k = 0; k < n; ++k) {
    const uint64_t s = k * sites / n;
    const uint64_t b = s % 4, x = (s / 4) % m, y = (s / 4 / m) % m, z = s / 4 / m / m;
    pos.push_back({a * (x + kBasis[b][0] + 0.25), a * (y + kBasis[b][1] + 0.25),
                   a * (z + kBasis[b][2] + 0.25)});
  }
  return pos;
}

std::vector<Vec3> maxwellian_velocities(uint32_t n, double temperature, uint64_t seed) {
  std::vector<Vec3> v(n);
  Vec3 mean{0, 0, 0};
  for (uint32_t i = 0; i < n; ++i) {
    RandomStream rng(seed, Stream::InitialVelocity, 0, i);
    v[i] = {rng.normal(), rng.normal(), rng.normal()};
    mean += v[i];
  }
  mean *= 1.0 / n;
  double sum2 = 0;
  for (auto& u : v) {
    u -= mean;
    sum2 += norm2(u);
  }
  const double scale = std::sqrt(3.0 * n * temperature / sum2);
  for (auto& u : v) u *= scale;
  return v;
}

}  // namespace grangas

namespace grangas {

std::vector<Vec3> maxwellian_velocities(uint32_t n, double temperature, uint64_t seed,
                                        const std::vector<double>& masses) {
  if (masses.size() != n) throw std::invalid_argument("maxwellian_velocities: one mass each");
  std::vector<Vec3> v(n);
  Vec3 p{0, 0, 0};
  double total = 0;
  for (uint32_t i = 0; i < n; ++i) {
    RandomStream rng(seed, Stream::InitialVelocity, 0, i);
    v[i] = (1.0 / std::sqrt(masses[i])) * Vec3{rng.normal(), rng.normal(), rng.normal()};
    p += masses[i] * v[i];
    total += masses[i];
  }
  const Vec3 u = (1.0 / total) * p;  // centre-of-mass velocity
  double sum2 = 0;
  for (uint32_t i = 0; i < n; ++i) {
    v[i] -= u;
    sum2 += masses[i] * norm2(v[i]);
  }
  const double scale = std::sqrt(3.0 * n * temperature / sum2);
  for (auto& w : v) w *= scale;
  return v;
}

}  // namespace grangas
