// engine/initial_state.hpp — the paper's start (Sec. II): spheres on a regular lattice with
// Maxwellian velocities at a given temperature and total momentum exactly zero.
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace grangas {

// N sites of the smallest fcc lattice of at least N sites filling the cube [0, L)^3, evenly
// spread (the density is uniform on every scale above the lattice spacing; fcc packs up to
// 0.74, so any fluid volume fraction fits). Throws std::invalid_argument if the spheres would overlap.
std::vector<Vec3> lattice_positions(uint32_t n, double box_length);

// Gaussian velocities keyed by (seed, particle id), shifted to zero mean and scaled so
// that T = sum |v|^2 / (3N) equals `temperature` (Eq. 6).
std::vector<Vec3> maxwellian_velocities(uint32_t n, double temperature, uint64_t seed);

}  // namespace grangas
