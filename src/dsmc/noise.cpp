// dsmc/noise.cpp — Gaussian white-noise increments of the DSMC (Eq. 3) and the momentum fix.
#include "dsmc/noise.hpp"

#include "core/random.hpp"
#include "core/ziggurat.hpp"

namespace grangas::dsmc {

NoiseSums add_increments(std::vector<Vec3>& v, uint32_t begin, uint32_t end, uint64_t seed,
                         uint64_t step, double sigma, const NoiseMasses& mx) {
  NoiseSums s;
  const Ziggurat& normal = Ziggurat::standard();
  for (uint32_t i = begin; i < end; ++i) {
    RandomStream rng(seed, Stream::DsmcNoise, step, i);
    const double x = normal(rng);
    const double y = normal(rng);
    const double z = normal(rng);
    const Vec3 xi{sigma * x, sigma * y, sigma * z};
    if (mx.species) {  // xi is a momentum: the velocity changes by xi / m
      const uint8_t sp = mx.species[i];
      s.ke_before += 0.5 * (mx.mass[sp] * norm2(v[i]));
      v[i] += mx.inv_mass[sp] * xi;
    } else {
      s.ke_before += 0.5 * norm2(v[i]);
      v[i] += xi;
    }
    s.xi_sum += xi;
  }
  return s;
}

double subtract_mean(std::vector<Vec3>& v, uint32_t begin, uint32_t end, const Vec3& mean,
                     const NoiseMasses& mx) {
  double ke = 0;
  if (mx.species) {
    for (uint32_t i = begin; i < end; ++i) {
      const uint8_t sp = mx.species[i];
      v[i] -= mx.inv_mass[sp] * mean;
      ke += 0.5 * (mx.mass[sp] * norm2(v[i]));
    }
    return ke;
  }
  for (uint32_t i = begin; i < end; ++i) {
    v[i] -= mean;
    ke += 0.5 * norm2(v[i]);
  }
  return ke;
}

}  // namespace grangas::dsmc
