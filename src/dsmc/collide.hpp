// dsmc/collide.hpp — one collision step of Bird's DSMC scheme (no-time-counter form, as used by
// Montanero & Santos, Granular Matter 2, 53 (2000)) in one group of particles of a spatially
// homogeneous gas: the collision term Q(f, f) of the Enskog-Boltzmann equation, paper Eq. 5.
//
// Rates. A pair (i, j) with relative velocity g collides with impact direction s (g.s > 0) at
// the rate (n chi sigma^2 / (N_g - 1)) K ds, so that one particle collides at
// omega = n chi pi sigma^2 <|g|> (the Enskog frequency, theory/enskog.hpp):
//   * hard spheres: K = g.s (total pi sigma^2 |g|): candidates are drawn at the majorant rate
//     with g_max = 2 max|v| >= |v_i - v_j| and accepted with probability |g| / g_max;
//   * pseudo-Maxwell molecules: K = <|g|>_T (g^.s), <|g|>_T = 4 sqrt(T/pi) the Maxwellian mean
//     relative speed at the current T — the hard-sphere Maxwellian frequency, but independent of
//     the pair's own |g|: every candidate collides.
// In both, s is drawn with density ~ g^.s on the hemisphere, and the inelastic rule
//   v_i' = v_i - (1 + e)/2 (g.s) s,  v_j' = v_j + (1 + e)/2 (g.s) s
// conserves momentum and removes (1 - e^2)/4 (g.s)^2 of kinetic energy (m = 1).
//
// Mixtures (hard spheres only): a pair of species s, t collides at the Enskog rate
// (n chi_st sigma_st^2 / (N_g - 1)) (g.s) ds, drawn at the majorant n pi max(chi sigma^2) g_max
// and accepted with probability w_st |g| / g_max, w_st = chi_st sigma_st^2 / max(chi sigma^2);
// the rule of the reduced mass, v_i' = v_i - (1 + e_st) m_t / (m_s + m_t) (g.s) s (and v_j'
// with m_s), removes (1 - e_st^2) mu_st (g.s)^2 / 2, mu_st = m_s m_t / (m_s + m_t). One unit
// species (w = 1, m = 1) is the rule above bit for bit: its factors reduce exactly.
#pragma once
#include <cstdint>
#include <vector>

#include "core/random.hpp"
#include "core/vec3.hpp"

namespace grangas::dsmc {

enum class Kernel { HardSpheres, Maxwell };

// The particles of a group: indices start, start + 1, ... (cyclic modulo n_total) of `v`.
struct Group {
  Vec3* v = nullptr;
  uint32_t n_total = 0, start = 0, size = 0;
  const uint8_t* species = nullptr;  // mixtures: species of each particle of `v`
  uint32_t index(uint32_t k) const {
    uint32_t i = start + k;
    if (i >= n_total) i -= n_total;
    return i;
  }
  Vec3& operator[](uint32_t k) const { return v[index(k)]; }
};

// The pair constants of a mixture's collisions, K x K row-major (dsmc/mixture.hpp builds them).
struct PairRule {
  uint32_t k = 0;
  std::vector<double> weight;  // w_st = chi_st sigma_st^2 / max(chi sigma^2), in (0, 1]
  std::vector<double> kick;    // (1 + e_st) m_t / (m_s + m_t): the velocity factor of s
  std::vector<double> loss;    // (1 - e_st^2) mu_st / 2: energy lost per (g.s)^2
};

struct CollisionCounts {
  uint64_t candidates = 0, collisions = 0;
  uint64_t majorant_raises = 0;  // |g| > g_max met after a collision in the same step
  double dissipated = 0;         // kinetic energy removed
};

struct CollisionStep {
  Kernel kernel = Kernel::HardSpheres;
  double restitution = 1;
  double rate_prefactor = 0;  // n chi pi sigma^2
  double mean_speed = 0;      // Maxwell only: <|g|>_T = 4 sqrt(T / pi) at the current T
  double dt = 0;
  const PairRule* mixture = nullptr;  // hard spheres of several species (Group::species)
};

// Impact direction s with density (g^.s) / pi on the hemisphere g^.s > 0: g^ + u, u uniform
// on the unit sphere, normalised (the Lambert construction). `ghat` must be a unit vector.
Vec3 lambert_direction(const Vec3& ghat, RandomStream& rng);

// Collides the particles of one group over one step dt with the stream `rng`.
CollisionCounts collide_group(const CollisionStep& step, const Group& group, RandomStream& rng);

}  // namespace grangas::dsmc
