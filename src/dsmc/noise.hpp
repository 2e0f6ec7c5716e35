// dsmc/noise.hpp — the white-noise (Fokker-Planck) step of the DSMC: the term F nabla_v^2 f of
// the Enskog-Boltzmann equation (paper Eq. 5, 7) integrated exactly over a time h for free
// particles, i.e. the Langevin Eq. 1-3 with <Gamma_i(t) Gamma_j(t')> = 2F d_ij d(t - t').
//
// Every particle gets a Gaussian increment xi_i with variance 2 F h per component; then the mean
// increment is subtracted so that the total momentum does not change (as the paired kicks of
// the MD, Sec. II). The subtraction lowers the variance of each increment by the factor
// (N - 1)/N, so the increments are drawn with variance 2 F h N / (N - 1): the energy input is
// exactly 3 N F h in the mean (dT/dt = +2F), for any N.
//
// Mixtures: xi_i is a momentum increment, the same random force on every grain whatever its
// mass (the MD's kicks, engine/kicks.cpp, Barrat & Trizac's convention), so a grain of species
// s changes velocity by (xi_i - ⟨xi⟩) / m_s and gains 3 F h / m_s of energy in the mean: the
// total momentum sum m v is kept and a species is heated in proportion to 1/m_s. Unit masses
// give the one-species numbers bit for bit.
//
// Randomness: particle i's increment in noise step k is a pure function of
// (seed, Stream::DsmcNoise, k, i), so the result does not depend on threads or blocks.
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace grangas::dsmc {

// Species of each particle and per-species masses (all null: the one-species gas, m = 1).
struct NoiseMasses {
  const uint8_t* species = nullptr;
  const double* mass = nullptr;
  const double* inv_mass = nullptr;
};

// Sums over a block of particles that the noise step needs (combined in block order).
struct NoiseSums {
  Vec3 xi_sum{0, 0, 0};  // sum of the raw increments
  double ke_before = 0;  // sum m v^2 / 2 before the increments
};

// Adds the raw increments (standard deviation `sigma` per component, normals from
// core/ziggurat.hpp) of noise step `step` to particles [begin, end) of `v`.
NoiseSums add_increments(std::vector<Vec3>& v, uint32_t begin, uint32_t end, uint64_t seed,
                         uint64_t step, double sigma, const NoiseMasses& masses = {});

// Subtracts `mean` (a mixture's: mean / m) from particles [begin, end); returns their kinetic
// energy afterwards.
double subtract_mean(std::vector<Vec3>& v, uint32_t begin, uint32_t end, const Vec3& mean,
                     const NoiseMasses& masses = {});

}  // namespace grangas::dsmc
