// engine/initial_state.hpp — the paper's start (Sec. II): spheres on a regular lattice with
// Maxwellian velocities at a given temperature and total momentum exactly zero.
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace grangas {

// N sites of the smallest fcc lattice of at least N sites filling the cube [0, L)^3, evenly
// spread (the density is uniform on every scale above the lattice spacing; fcc packs up to
// 0.74, so any fluid volume fraction fits). Throws std::invalid_argument if spheres of the
// given diameter (a mixture's largest) would overlap: a mixture of largest diameter
// sigma_max fits while N pi sigma_max^3 / 6 <= 0.74 L^3, i.e. nu <= 0.74 <sigma^3> / sigma_max^3.
std::vector<Vec3> lattice_positions(uint32_t n, double box_length, double diameter = 1.0);

// Gaussian velocities keyed by (seed, particle id), shifted to zero mean and scaled so
// that T = sum |v|^2 / (3N) equals `temperature` (Eq. 6).
std::vector<Vec3> maxwellian_velocities(uint32_t n, double temperature, uint64_t seed);

// A mixture at one temperature: particle k of mass masses[k] gets the same Gaussian draws
// divided by sqrt(m_k), the centre-of-mass velocity removed (sum m v = 0 up to round-off) and
// all scaled so that sum m |v|^2 / (3N) = temperature. All masses 1: the function above.
std::vector<Vec3> maxwellian_velocities(uint32_t n, double temperature, uint64_t seed,
                                        const std::vector<double>& masses);

}  // namespace grangas
