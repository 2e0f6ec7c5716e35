// io/snapshot_species.hpp — the check every trajectory writer makes of a Snapshot's species
// fields (core/snapshot.hpp) before writing them, so that a file never names a species it
// does not describe.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>

#include "core/snapshot.hpp"

namespace grangas {

// Throws std::invalid_argument unless species, species_name, species_diameter and
// species_mass describe the snapshot's particles (all empty: a gas without species).
inline void check_snapshot_species(const Snapshot& snap) {
  const std::size_t k = snap.species_diameter.size();
  if (k == 0 && snap.species.empty() && snap.species_mass.empty() && snap.species_name.empty())
    return;
  if (k == 0 || snap.species.size() != snap.pos.size() || snap.species_mass.size() != k ||
      k > 256 || snap.species_name.size() > k)
    throw std::invalid_argument("trajectory: the snapshot's species fields do not fit it");
  for (uint8_t s : snap.species)
    if (s >= k) throw std::invalid_argument("trajectory: a particle's species is out of range");
  // Names are one word (a column of the text formats) and distinct (H5MD's enumeration).
  for (std::size_t s = 0; s < k; ++s) {
    const std::string a = species_label(snap, s);
    if (a.find_first_of(" \t\r\n\"'") != std::string::npos)
      throw std::invalid_argument("trajectory: species name '" + a + "' is not one word");
    for (std::size_t t = 0; t < s; ++t)
      if (species_label(snap, t) == a)
        throw std::invalid_argument("trajectory: two species are named '" + a + "'");
  }
}

}  // namespace grangas
