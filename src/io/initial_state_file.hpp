// io/initial_state_file.hpp — a run's starting state read from a file (`system.initial =
// "FILE[:FRAME]"`): one frame of an H5MD trajectory (trajectory.h5, final.h5; default the last
// frame) or of an extended-XYZ file (Lattice + Properties with pos and velo, as grangas and ASE
// write it), with its species, checked so that the engine can start from it
// (io/particle_check.hpp): a cubic periodic box, finite numbers, N >= 2, species the run has
// and no two spheres closer than sigma_ij (O(N) with a cell grid; the pair and its distance
// are named). Every failure is an InputError of one line naming the
// file.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "io/particle_check.hpp"  // find_overlap, the shared checks

namespace grangas {

struct InitialState {
  std::string path;       // the file
  std::size_t frame = 0;  // the frame read
  double time = 0;        // that frame's time (informational; a run restarts its clock at 0)
  double box_length = 0;
  std::vector<Vec3> pos, vel;  // by particle id 0..N-1 (the file's id order)
  // Each particle's species by id, an index into the run's species (RunSpecies); empty when
  // the run has none (the one-species gas).
  std::vector<uint8_t> species;
};

// The species a run is configured with ([[species]]: names, diameters sigma_s, masses m_s);
// empty: the one-species gas of sigma = m = 1.
struct RunSpecies {
  std::vector<std::string> name;
  std::vector<double> diameter, mass;
  bool empty() const { return name.empty(); }
};

// "FILE" or "FILE:FRAME" (FRAME a non-negative integer, or negative counting from the end:
// -1 = the last frame, the default). Throws InputError naming system.initial.
struct InitialSpec {
  std::string path;
  long long frame = -1;
};
InitialSpec parse_initial_spec(const std::string& spec);

// Reads and checks the frame. Positions outside [0, L) are wrapped into the box (a file that is
// already wrapped is read bit for bit). The file's species (H5MD `species` with `mass` and
// `diameter`; the extended-XYZ species column with masses and radius) are matched to `run` by
// name: a species the run does not have, a diameter or mass that is not positive or differs
// from the run's, a mixture file for a run without species (or a file without species for a
// mixture run of more than one species) is refused, and no two spheres may be closer than
// sigma_ij (io/initial_species.cpp).
InitialState read_initial_state(const std::string& spec, const RunSpecies& run = {});

}  // namespace grangas
