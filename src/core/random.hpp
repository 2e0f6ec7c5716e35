// core/random.hpp — counter-based random streams (Philox4x32-10, Random123).
//
// As in HOOMD-blue, every random number is a pure function of
// (seed, stream, step, particle): no generator state to save for restart,
// and results do not depend on the order in which particles are processed.
#pragma once
#include <Random123/philox.h>

#include <cmath>
#include <cstdint>
#include <numbers>

namespace grangas {

// Named streams so that independent uses never share numbers.
enum class Stream : uint32_t {
  InitialVelocity = 1,
  KickPairing = 2,
  KickGaussian = 3,
  KickSelection = 4,
  Dsmc = 5,
  ReplicaSeed = 6,   // run/replica.hpp: seeds of the replicas of a run
  DsmcNoise = 7,     // dsmc/noise.cpp: white-noise increments of the DSMC (Dsmc: its collisions)
  SamplePhase = 12,  // run/replica.cpp: phase of data set k within the kick cycle
  SpeciesPlacement = 13,  // run/mixture.cpp: which particle ids get which species
  Test = 99,
};

class RandomStream {
 public:
  RandomStream(uint64_t seed, Stream stream, uint64_t step, uint32_t particle)
      : ctr_{{uint32_t(step), uint32_t(step >> 32), particle, 0u}},
        key_{{uint32_t(seed) ^ (uint32_t(stream) * 0x9E3779B9u), uint32_t(seed >> 32)}} {}

  // Next uniform 32-bit word; a fresh Philox block every four words.
  uint32_t next_u32() {
    if (used_ == 4) {
      block_ = gen_(ctr_, key_);
      ctr_.v[3]++;
      used_ = 0;
    }
    return block_.v[used_++];
  }
  // Uniform in (0,1): 53-bit mantissa, never exactly 0 or 1 (safe for log).
  double uniform() {
    uint64_t a = next_u32() >> 5, b = next_u32() >> 6;  // 27 + 26 bits
    return (double(a * 67108864u + b) + 0.5) * (1.0 / 9007199254740992.0);
  }
  // Unbiased integer in [0, n): the high word of r n, rejected while its low word is below
  // 2^32 mod n (Lemire 2019). That limit is < n, so it is computed (a division) only when the
  // low word is below n, once in 2^32 / n draws; the numbers are those of always computing it.
  uint32_t below(uint32_t n) {
    uint64_t m = uint64_t(next_u32()) * n;
    if (uint32_t(m) < n) {
      const uint32_t limit = uint32_t(-n) % n;  // 2^32 mod n
      while (uint32_t(m) < limit) m = uint64_t(next_u32()) * n;
    }
    return uint32_t(m >> 32);
  }
  // Standard normal by Box–Muller; the second variate is cached.
  double normal() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    double u1 = uniform(), u2 = uniform();
    double r = std::sqrt(-2.0 * std::log(u1));
    double phi = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(phi);
    have_spare_ = true;
    return r * std::cos(phi);
  }

 private:
  using Philox = r123::Philox4x32;
  Philox gen_;
  Philox::ctr_type ctr_;
  Philox::key_type key_;
  Philox::ctr_type block_{};
  int used_ = 4;
  bool have_spare_ = false;
  double spare_ = 0;
};

}  // namespace grangas
