// io/initial_species.hpp — the species of a system.initial frame matched to the run's
// (io/initial_state_file.hpp): what the file says of each particle's species, and the one
// resolution of it against RunSpecies, shared by the H5MD and extended-XYZ readers.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "io/initial_state_file.hpp"

namespace grangas {

// A file's species: per particle (by id) an index into name; per species its diameter and
// mass, NaN where the file gives none (an XYZ file without radius or masses columns).
// `given` is false when the file says nothing of species (an H5MD file without `species`).
struct FileSpecies {
  bool given = false;
  std::vector<uint8_t> of;
  std::vector<std::string> name;
  std::vector<double> diameter, mass;
};

// Fills s.species from `file` against `run` and returns each particle's radius for the
// overlap check (empty: sigma = 1 for all). Throws InputError naming system.initial and the
// file with the first problem: a diameter or mass not finite and > 0, a species name the run
// does not have, a diameter or mass other than the run's, species for a run without any.
std::vector<double> resolve_initial_species(InitialState& s, const FileSpecies& file,
                                            const RunSpecies& run);

}  // namespace grangas
