// dsmc/noise.cpp — Gaussian white-noise increments of the DSMC (Eq. 3) and the momentum fix.
#include "dsmc/noise.hpp"

#include "core/random.hpp"
#include "core/ziggurat.hpp"

namespace grangas::dsmc {

NoiseSums add_increments(std::vector<Vec3>& v, uint32_t begin, uint32_t end, uint64_t seed,
                         uint64_t step, double sigma) {
  NoiseSums s;
  const Ziggurat& normal = Ziggurat::standard();
  for (uint32_t i = begin; i < end; ++i) {
    RandomStream rng(seed, Stream::DsmcNoise, step, i);
    const double x = normal(rng);
    const double y = normal(rng);
    const double z = normal(rng);
    const Vec3 xi{sigma * x, sigma * y, sigma * z};
    s.ke_before += 0.5 * norm2(v[i]);
    v[i] += xi;
    s.xi_sum += xi;
  }
  return s;
}

double subtract_mean(std::vector<Vec3>& v, uint32_t begin, uint32_t end, const Vec3& mean) {
  double ke = 0;
  for (uint32_t i = begin; i < end; ++i) {
    v[i] -= mean;
    ke += 0.5 * norm2(v[i]);
  }
  return ke;
}

}  // namespace grangas::dsmc
