#include "forcing/white_noise.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/random.hpp"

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

namespace {

// Ziggurat tables for f(x) = exp(-x^2/2): 128 layers of equal area V, the base layer
// including the tail beyond R (Doornik 2005, Table 1 constants).
struct Ziggurat {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;
  static constexpr double kV = 9.91256303526217e-3;
  double x[kLayers + 1];
  double ratio[kLayers];  // x[i+1] / x[i]: below it a draw is inside layer i's rectangle
  Ziggurat() {
    double f = std::exp(-0.5 * kR * kR);
    x[0] = kV / f;  // the base "rectangle" extended so that its area is V
    x[1] = kR;
    x[kLayers] = 0;
    for (int i = 2; i < kLayers; ++i) {
      x[i] = std::sqrt(-2.0 * std::log(kV / x[i - 1] + f));
      f = std::exp(-0.5 * x[i] * x[i]);
    }
    for (int i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
  }
};
// Built on first use (a function-local static: safe against static initialisation order).
const Ziggurat& zig() {
  static const Ziggurat z;
  return z;
}

inline uint64_t next_u64(RandomStream& rng) {
  const uint64_t hi = rng.next_u32();
  return hi << 32 | rng.next_u32();
}
// Uniform in (0, 1), 53 bits, never 0 or 1.
inline double uniform53(uint64_t w) { return (double(w >> 11) + 0.5) * (1.0 / 9007199254740992.0); }

double normal_zig(RandomStream& rng) {
  const Ziggurat& kZig = zig();
  for (;;) {
    const uint64_t w = next_u64(rng);
    const int i = int(w & 0x7F);                // layer: the low 7 bits
    const double u = 2.0 * uniform53(w) - 1.0;  // abscissa in (-1, 1): the high 53 bits
    if (std::fabs(u) < kZig.ratio[i]) return u * kZig.x[i];  // inside the rectangle: ~99 %
    if (i == 0) {  // the tail beyond R (Marsaglia 1964), exact
      double t, y;
      do {
        t = std::log(uniform53(next_u64(rng))) / kZig.kR;
        y = std::log(uniform53(next_u64(rng)));
      } while (-2.0 * y < t * t);
      return u < 0 ? t - kZig.kR : kZig.kR - t;
    }
    // The wedge between the rectangle of layer i and the curve.
    const double xx = u * kZig.x[i];
    const double f0 = std::exp(-0.5 * (kZig.x[i] * kZig.x[i] - xx * xx));
    const double f1 = std::exp(-0.5 * (kZig.x[i + 1] * kZig.x[i + 1] - xx * xx));
    if (f1 + uniform53(next_u64(rng)) * (f0 - f1) < 1.0) return xx;
  }
}

}  // namespace

Vec3 WhiteNoise::kick(uint64_t step, uint32_t pair) const {
  RandomStream rng(p_.seed, Stream::KickGaussian, step, pair);
  const double x = normal_zig(rng);
  const double y = normal_zig(rng);
  const double z = normal_zig(rng);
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
