// measure/species_sampling.hpp — what the Sampler measures per species of a mixture, in each
// species' own thermal units (docs/mixtures.md):
//   T_s = m_s <|v - u|^2>_s / 3, u the centre-of-mass velocity, T = sum_s x_s T_s,
//   c^2 = m_s |v - u|^2 / (2 T_s), a_1..a_3 of Eq. 20 on those c^2, f_s(c) of Eq. 22.
// Plain functions over one snapshot; the Sampler accumulates their rows (sampler.cpp).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/snapshot.hpp"
#include "measure/speed_distribution.hpp"

namespace grangas::measure {

// The species a sampler splits its particles by (each snapshot's `species` says which particle
// is which); empty = one kind of sphere (nothing per species).
struct SpeciesSpec {
  std::vector<std::string> names;  // per species
  std::vector<double> mass;        // m_s
  bool empty() const { return names.empty(); }
  std::size_t size() const { return names.size(); }
};

// Values per species in a row, in this order.
enum SpeciesValue { kSpeciesT, kSpeciesRatio, kSpeciesA1, kSpeciesA2, kSpeciesA3, kSpeciesValues };

struct SpeciesRow {
  std::vector<double> values;  // [s * kSpeciesValues + SpeciesValue]
  std::vector<double> f;       // [s * bins.n + k]: f_s(c) of Eq. 22 in species s's own c
};

// One data set. Throws std::invalid_argument unless every particle of the snapshot has a
// species of `spec`.
SpeciesRow species_row(const Snapshot& snap, const SpeciesSpec& spec, const SpeedBins& bins);

}  // namespace grangas::measure
