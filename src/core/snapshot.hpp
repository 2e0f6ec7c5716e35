// core/snapshot.hpp — the state that flows from the engine to the samplers.
// The engine fills it at a data-set time; samplers read it and know nothing of the engine.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace grangas {

struct Snapshot {
  double time = 0;          // simulation time (units sigma sqrt(m/T0))
  double box_length = 0;    // L, periodic cube [0, L)^3
  std::vector<uint32_t> id; // particle labels (arrays are kept in spatial order, ids are stable)
  std::vector<Vec3> pos;    // positions in [0, L)
  std::vector<Vec3> vel;    // velocities
  // A mixture's species (engine/species.hpp); all empty for the one-species gas (sigma = m = 1).
  // species[k] is particle k's species, an index into the per-species name, diameter and mass;
  // the trajectory writers store them in every format (docs/formats.md).
  std::vector<uint8_t> species;
  std::vector<std::string> species_name;  // "" = the default name (species_label below)
  std::vector<double> species_diameter, species_mass;
  bool has_species() const { return !species_diameter.empty(); }
};

// The name species s is written under: its own, else HOOMD's default type names A, B, ..., Z
// (then T26, T27, ...), so that a file always names every species.
inline std::string species_label(const Snapshot& snap, std::size_t s) {
  if (s < snap.species_name.size() && !snap.species_name[s].empty()) return snap.species_name[s];
  return s < 26 ? std::string(1, char('A' + s)) : "T" + std::to_string(s);
}

}  // namespace grangas
