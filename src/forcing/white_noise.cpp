#include "forcing/white_noise.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/random.hpp"
#include "core/ziggurat.hpp"

namespace grangas {

WhiteNoise::WhiteNoise(const WhiteNoiseParams& p, uint32_t n_particles) : p_(p), n_(n_particles) {
  if (p_.kicked < 2 || p_.kicked > n_ || (p_.kicked & 1u))
    throw std::invalid_argument("WhiteNoise: N_k must be even and in [2, N]");
  if (!(p_.interval > 0)) throw std::invalid_argument("WhiteNoise: interval must be > 0");
  sigma_ = sigma_for(p_.strength);
}

double WhiteNoise::sigma_for(double f) const { return std::sqrt(2.0 * f * mean_interval()); }

void WhiteNoise::select_all(uint64_t step, std::vector<uint32_t>& slot_of_id) const {
  // Fisher-Yates over ids; the first N_k entries, taken two by two, are the pairs.
  perm_.resize(n_);
  std::iota(perm_.begin(), perm_.end(), 0u);
  RandomStream rng(p_.seed, Stream::KickPairing, step, 0);
  const uint32_t take = p_.kicked;
  for (uint32_t k = 0; k < take && k + 1 < n_; ++k) {
    uint32_t j = k + rng.below(n_ - k);
    std::swap(perm_[k], perm_[j]);
  }
  slot_of_id.assign(n_, kNotKicked);
  for (uint32_t k = 0; k < take; ++k) slot_of_id[perm_[k]] = k;
}

void WhiteNoise::select_few(uint64_t step, std::vector<uint32_t>& ids) const {
  // Few particles: draw ids and reject repeats (N_k << N, so repeats are rare).
  RandomStream rng(p_.seed, Stream::KickSelection, step, 0);
  ids.clear();
  mark_.resize(n_, 0);
  while (ids.size() < p_.kicked) {
    uint32_t id = rng.below(n_);
    if (!mark_[id]) {
      mark_[id] = 1;
      ids.push_back(id);
    }
  }
  for (uint32_t id : ids) mark_[id] = 0;
}

Vec3 WhiteNoise::kick(uint64_t step, uint32_t pair) const {
  RandomStream rng(p_.seed, Stream::KickGaussian, step, pair);
  const Ziggurat& normal = Ziggurat::standard();
  const double x = normal(rng);
  const double y = normal(rng);
  const double z = normal(rng);
  return {sigma_ * x, sigma_ * y, sigma_ * z};
}

void WhiteNoise::kicks(uint64_t step, std::vector<Vec3>& xi) const {
  const uint32_t pairs = p_.kicked / 2;
  xi.resize(pairs);
  kicks(step, xi.data(), 0, pairs);
}

void WhiteNoise::kicks(uint64_t step, Vec3* xi, uint32_t p0, uint32_t p1) const {
  for (uint32_t p = p0; p < p1; ++p) xi[p] = kick(step, p);
}

}  // namespace grangas
