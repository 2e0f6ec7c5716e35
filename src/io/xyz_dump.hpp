// io/xyz_dump.hpp — text trajectories for OVITO (and ASE, VMD, MDAnalysis): extended XYZ and the
// LAMMPS text dump, one frame per Snapshot, particles in id order (docs/formats.md).
//
// Extended XYZ, per frame (one line each; species "X": one kind of sphere):
//   N
//   Lattice="L 0 0 0 L 0 0 0 L" Properties=species:S:1:pos:R:3:masses:R:1:momenta:R:3 Time=t
//   pbc="T T T"
//   X x y z 1 px py pz                                           (N rows)
// ASE knows `momenta` and `masses` (not `velo`): with m = 1, get_velocities() returns v.
// A mixture (Snapshot::species) writes its species' names, masses m_s, momenta m_s v and adds
// the column radius:R:1 (sigma_s / 2); its LAMMPS rows have type = species + 1, radius
// sigma_s / 2 and an added mass column before v_time. A gas without species keeps the bytes
// above (docs/formats.md, "Species").
// LAMMPS dump, per frame (the 9 header lines MDAnalysis' DumpReader expects):
//   ITEM: TIMESTEP / step / ITEM: NUMBER OF ATOMS / N / ITEM: BOX BOUNDS pp pp pp / 0 L (x3)
//   ITEM: ATOMS id type x y z vx vy vz radius v_time / id+1 1 x y z vx vy vz 0.5 t   (N rows)
// The time rides in the per-atom column v_time (what LAMMPS writes for `variable time atom
// time` in `dump custom`), not in an ITEM: TIME block: MDAnalysis 2.4 reads a frame as exactly
// N + 9 lines with the step (an integer) on line 2, so any header block breaks it, and the
// header has no other place for a real number (docs/formats.md). LAMMPS ids are 1-based, so
// the dump's id is the grangas id + 1. Numbers are written as the shortest text that reads
// back to the same double. Units are reduced (sigma = m = 1).
#pragma once
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "core/snapshot.hpp"

namespace grangas {

// The text of one frame. Throws std::invalid_argument if pos, vel (and id, if any) differ in size.
std::string extxyz_frame(const Snapshot& snap);
std::string lammps_frame(const Snapshot& snap, int64_t step);

// Writes the frames to `path`: atomically replacing it (io/atomic_file.hpp), or with `append`
// added at its end (the file is created if missing). LAMMPS frame k gets TIMESTEP first_step + k.
// Throws std::system_error naming `path` on I/O failure.
void write_extxyz(const std::filesystem::path& path, std::span<const Snapshot> snaps,
                  bool append = false);
void write_lammps_dump(const std::filesystem::path& path, std::span<const Snapshot> snaps,
                       bool append = false, int64_t first_step = 0);

}  // namespace grangas
