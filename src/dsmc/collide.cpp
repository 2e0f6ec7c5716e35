// dsmc/collide.cpp — the collision step of one group (Bird's no-time-counter scheme).
#include "dsmc/collide.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grangas::dsmc {

Vec3 lambert_direction(const Vec3& ghat, RandomStream& rng) {
  for (;;) {
    const double z = 2.0 * rng.uniform() - 1.0;
    const double phi = 2.0 * std::numbers::pi * rng.uniform();
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Vec3 w = ghat + Vec3{r * std::cos(phi), r * std::sin(phi), z};
    const double len = norm(w);
    if (len > 1e-12) return (1.0 / len) * w;  // |w| = 2 (g^.s): zero only for u = -g^
  }
}

namespace {

// One template for both: kMix reads the pair's species, weight and reduced-mass factors; with
// one unit species those are w = 1, kick = (1 + e) * 0.5 and loss = (1 - e^2) * 0.5 * 0.5,
// exactly the monodisperse numbers, so the two instances agree bit for bit.
template <bool kMix>
CollisionCounts collide(const CollisionStep& step, const Group& group, RandomStream& rng) {
  CollisionCounts out;
  const uint32_t n = group.size;
  if (n < 2) return out;
  const bool hs = kMix || step.kernel == Kernel::HardSpheres;
  // Majorant of |g| over all pairs of the group at the start of the step.
  double g_max = 0;
  if (hs) {
    double v2 = 0;
    for (uint32_t k = 0; k < n; ++k) v2 = std::max(v2, norm2(group[k]));
    g_max = 2.0 * std::sqrt(v2);
    if (g_max == 0) return out;
  }
  // Expected candidates: (N_g / 2) x (rate per particle at the majorant) x dt; the fraction is
  // resolved by one uniform number so that the mean is exact.
  const double per_particle = step.rate_prefactor * (hs ? g_max : step.mean_speed) * step.dt;
  const double expected = 0.5 * n * per_particle;
  const auto candidates = static_cast<uint64_t>(std::floor(expected + rng.uniform()));
  const double kick_factor = 0.5 * (1.0 + step.restitution);
  const double loss_factor = 0.25 * (1.0 - step.restitution * step.restitution);
  const PairRule* rule = step.mixture;
  out.candidates = candidates;
  for (uint64_t c = 0; c < candidates; ++c) {
    const uint32_t i = rng.below(n);
    uint32_t j = rng.below(n - 1);
    if (j >= i) ++j;
    const uint32_t ii = group.index(i), jj = group.index(j);
    Vec3& vi = group.v[ii];
    Vec3& vj = group.v[jj];
    const Vec3 g = vi - vj;
    const double gg = norm(g);
    size_t st = 0, ts = 0;
    if constexpr (kMix) {
      const size_t a = group.species[ii], b = group.species[jj];
      st = a * rule->k + b;
      ts = b * rule->k + a;
    }
    if (hs) {
      if (gg > g_max) {  // only after collisions of this step raised a speed
        g_max = gg;
        ++out.majorant_raises;
      }
      const double accept = kMix ? gg * rule->weight[st] : gg;
      if (rng.uniform() * g_max >= accept) continue;
    }
    if (gg == 0) continue;  // equal velocities: nothing to change
    const Vec3 s = lambert_direction((1.0 / gg) * g, rng);
    const double gn = dot(g, s);
    if constexpr (kMix) {
      vi -= (rule->kick[st] * gn) * s;
      vj += (rule->kick[ts] * gn) * s;
      out.dissipated += rule->loss[st] * gn * gn;
    } else {
      const Vec3 d = (kick_factor * gn) * s;
      vi -= d;
      vj += d;
      out.dissipated += loss_factor * gn * gn;
    }
    ++out.collisions;
  }
  return out;
}

}  // namespace

CollisionCounts collide_group(const CollisionStep& step, const Group& group, RandomStream& rng) {
  return step.mixture ? collide<true>(step, group, rng) : collide<false>(step, group, rng);
}

}  // namespace grangas::dsmc
