// forcing/white_noise.hpp — pairwise Gaussian white-noise kicks (paper Sec. II, Eqs. 1-4).
//
// Every kick event (interval dt), N_k particles chosen at random are paired; the two of a
// pair get equal and opposite velocity changes +xi, -xi, so total momentum is conserved.
// F is the Langevin strength of Eq. 3, <Gamma_i(t) Gamma_j(t')> = 2 F delta_ij delta(t-t'),
// hence dT/dt = 2F. A particle is kicked on average every dtbar = dt N / N_k, so each
// component of xi has variance 2 F dtbar. (The paper's Eq. 4 writes sqrt(F dt): its F is
// twice the F of Eq. 3; see docs/theory.md.)
//
// All randomness is counter based: pairing keyed by (seed, KickPairing, step), the pair's
// Gaussian by (seed, KickGaussian, step, pair), and both act on particle ids, so the kicks
// do not depend on how an engine orders its arrays.
//
// The Gaussians are drawn by core/ziggurat.hpp (Marsaglia & Tsang's ziggurat in Doornik's 2005
// form, an exact N(0,1) sampler shared with the DSMC): about 99 % of draws cost one word pair
// and a multiply, against a log, a square root and a sine-cosine pair for Box-Muller.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace grangas {

struct WhiteNoiseParams {
  double strength = 0;  // F (Eq. 3)
  double interval = 0;  // dt between kick events (simulation time units)
  uint32_t kicked = 0;  // N_k, even, 2 <= N_k <= N
  uint64_t seed = 1;
};

class WhiteNoise {
 public:
  static constexpr uint32_t kNotKicked = 0xFFFFFFFFu;

  WhiteNoise(const WhiteNoiseParams& p, uint32_t n_particles);

  double interval() const { return p_.interval; }
  uint32_t kicked() const { return p_.kicked; }
  double strength() const { return p_.strength; }
  void set_strength(double f) {
    p_.strength = f;
    sigma_ = sigma_for(f);
  }
  // Mean kick interval per particle, dtbar = dt N / N_k.
  double mean_interval() const { return p_.interval * n_ / p_.kicked; }
  // True when a kick touches so many particles that re-predicting all of them in one batch
  // is cheaper than re-predicting them one by one.
  bool global() const { return 2 * uint64_t(p_.kicked) > n_; }

  // Kick event `step`: slot_of_id[id] = 2*pair + side for kicked ids, kNotKicked otherwise.
  void select_all(uint64_t step, std::vector<uint32_t>& slot_of_id) const;
  // Kick event `step`, few particles: ids[2p], ids[2p+1] form pair p (distinct ids).
  void select_few(uint64_t step, std::vector<uint32_t>& ids) const;
  // Velocity change of the first particle of `pair`; the second gets the negative.
  Vec3 kick(uint64_t step, uint32_t pair) const;
  Vec3 kick_for_slot(uint64_t step, uint32_t slot) const {
    Vec3 xi = kick(step, slot >> 1);
    return (slot & 1u) ? -xi : xi;
  }
  // xi[p] = kick(step, p) for every pair p < N_k / 2 (each pair's xi computed once).
  void kicks(uint64_t step, std::vector<Vec3>& xi) const;
  // The same for pairs [p0, p1) into xi[p0 .. p1) (disjoint ranges may run on threads at once).
  void kicks(uint64_t step, Vec3* xi, uint32_t p0, uint32_t p1) const;
  uint32_t pairs() const { return p_.kicked / 2; }
  // Bytes of the scratch arrays.
  size_t bytes() const { return perm_.capacity() * 4 + mark_.capacity(); }
  // Frees them (they are re-made by the next selection).
  void release_scratch() const {
    std::vector<uint32_t>().swap(perm_);
    std::vector<uint8_t>().swap(mark_);
  }

 private:
  double sigma_for(double f) const;
  WhiteNoiseParams p_;
  uint32_t n_;
  double sigma_;  // sqrt(2 F dtbar), the per-component standard deviation of xi
  mutable std::vector<uint32_t> perm_;  // scratch for select_all
  mutable std::vector<uint8_t> mark_;   // scratch for select_few (all zero between calls)
};

}  // namespace grangas
