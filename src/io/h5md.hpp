// io/h5md.hpp — trajectories in H5MD 1.1 (https://www.nongnu.org/h5md/): H5mdWriter appends
// one Snapshot per data set to trajectory.h5, H5mdReader reads them back for `grangas analyze`.
//
// Layout (docs/formats.md):
//   /h5md                      attrs version = [1, 1]; author/ name; creator/ name, version
//   /particles/all/box         attrs dimension = 3, boundary = ["periodic"] x 3
//   /particles/all/box/edges/{step, time, value [frames x 3 x 3]}   diag(L, L, L) every frame
//   /particles/all/position/{step, time, value [frames x N x 3]}    float64, chunked, extendable
//   /particles/all/velocity/{step, time, value [frames x N x 3]}
//   /particles/all/id          int64 [N], the particle ids; rows of value are in this (id) order
//   /particles/all/engine_order/{step, time, value [frames x N]}    uint32: the ids in the
//                              engine's array order (grangas extension, see read_engine_order)
//   /particles/all/{species, mass, diameter}   [N] in id order, a mixture only (Snapshot::species):
//                              H5MD 1.1's Enumeration species (member names = species names)
//                              and Float mass; diameter is a grangas extension (GSD's name)
//   /parameters/config_toml    the run's resolved configuration (when given)
// box/edges is time-dependent although the box is fixed: MDAnalysis 2.x reads only that form.
// One `step` and one `time` dataset are shared by hard links between the three elements.
// No `unit` attributes: the units are reduced (sigma = m = 1, time sigma sqrt(m/T0)), which no
// H5MD reader can convert; open with MDAnalysis as Universe(path, format="H5MD",
// topology_format="MINIMAL", n_atoms=N, convert_units=False).
//
// Nothing is damaged on failure: the writer writes `<path>.part` (flushed after every frame, so a
// crashed run leaves a readable .part with the frames so far) and only close() moves it to
// `path` (fsync, rename, fsync of the directory). A writer destroyed without close() leaves the
// .part and never touches `path`. The disk space of each frame is reserved before HDF5 writes it
// (h5::reserve_space), so a full disk is refused with one line and the .part keeps every frame
// before it. One writer per thread at most: append from one thread
// (several writers in several threads rely on HDF5's thread-safe build, which Debian ships).
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/snapshot.hpp"

namespace grangas {

class H5mdWriter {
 public:
  // Creates `path`.part (truncating a stale one). Throws std::runtime_error on HDF5 errors.
  H5mdWriter(const std::filesystem::path& path, double box_length, std::size_t n_particles,
             std::string creator_version, const std::string& config_toml = "");
  // Continues the .part of an interrupted run after its checkpoint: keeps its first
  // `keep_frames` frames (frames appended after the checkpoint are dropped) and appends from
  // there. A published `path` without a .part (the run died between close() and its last
  // checkpoint) is moved back to the .part and continued. Throws std::runtime_error if neither
  // exists, or the file is unreadable, holds fewer frames, or has another N or box.
  // With keep_frames = 0 (a checkpoint before the first data set) nothing is lost by starting
  // over: a missing or damaged .part is created anew, as the constructor does.
  // A file written at once (final.h5): built in memory, and close() writes `path` through
  // io/atomic_file (no .part; a full disk leaves `path` as it was).
  static H5mdWriter in_memory(const std::filesystem::path& path, double box_length,
                              std::size_t n_particles, std::string creator_version,
                              const std::string& config_toml = "");
  static H5mdWriter resume(const std::filesystem::path& path, double box_length,
                           std::size_t n_particles, std::size_t keep_frames,
                           std::string creator_version = "", const std::string& config_toml = "");
  ~H5mdWriter();
  H5mdWriter(H5mdWriter&&) noexcept;
  H5mdWriter& operator=(H5mdWriter&&) noexcept;

  // One frame; `step` defaults to the frame index. The snapshot's particles are written in id
  // order; the ids must be the same set in every frame, the box and N those of the constructor.
  // Throws std::invalid_argument for a snapshot that does not fit, std::runtime_error on I/O.
  void append(const Snapshot& snap);
  void append(const Snapshot& snap, int64_t step);
  std::size_t frames() const;

  // Flushes, closes and renames `path`.part to `path`. Idempotent.
  void close();

  const std::filesystem::path& path() const;
  const std::filesystem::path& part_path() const;

 private:
  struct Impl;
  explicit H5mdWriter(std::unique_ptr<Impl> impl);
  static std::unique_ptr<Impl> make_impl(const std::filesystem::path& path, double box_length,
                                         std::size_t n_particles);
  std::unique_ptr<Impl> impl_;
};

class H5mdReader {
 public:
  // Opens an H5MD file read-only (trajectory.h5 or a salvaged .part). Throws
  // std::runtime_error naming the file if it is not an H5MD trajectory with positions.
  explicit H5mdReader(const std::filesystem::path& path);
  ~H5mdReader();
  H5mdReader(H5mdReader&&) noexcept;

  std::size_t frames() const;
  std::size_t n_particles() const;
  double box_length() const;  // edges[0][0] of frame 0 (the box is a fixed cube)
  const std::vector<uint32_t>& ids() const;
  int64_t step(std::size_t frame) const;
  // Frame `frame` as a Snapshot (time, box_length, id, pos, vel and the species if the file
  // has them; particles in id order). Throws std::runtime_error if particles of one species
  // differ in diameter or mass, or the species elements are time-dependent.
  Snapshot read(std::size_t frame) const;
  // The same frame with its particles in the engine's array order of that data set, as the
  // run's samplers saw it (engine_order); feeding these to a Sampler repeats the run's sums in
  // the same order, hence its numbers bit for bit. Id order if the file has no engine_order.
  Snapshot read_engine_order(std::size_t frame) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grangas
