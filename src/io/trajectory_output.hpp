// io/trajectory_output.hpp — the run's trajectory files, chosen by [output]: nothing unless
// output.snapshots; then trajectory.h5 (H5MD, output.snapshot_format = "h5md"), trajectory.xyz
// ("extxyz"), trajectory.lammpsdump ("lammps") or all three ("all") in the run directory.
//
// Each file is written as <name>.part, one frame per append(), and renamed to <name> by
// close(): a run that dies leaves only .part files (readable up to the last complete frame)
// and never a file that looks finished. Not thread-safe: append from one thread, in order.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/snapshot.hpp"
#include "io/config.hpp"

namespace grangas {

class H5mdWriter;

class TrajectoryOutput {
 public:
  // `config_toml` (optional) is stored in trajectory.h5's /parameters. `keep_frames` > 0
  // continues the .part files of an interrupted run from its checkpoint: their first
  // `keep_frames` frames are kept, later ones dropped (io/h5md.hpp, H5mdWriter::resume).
  // Throws std::runtime_error if a file cannot be created or continued.
  TrajectoryOutput(const OutputConfig& output, const std::filesystem::path& dir, double box_length,
                   std::size_t n_particles, const std::string& config_toml = "",
                   std::size_t keep_frames = 0);
  ~TrajectoryOutput();
  TrajectoryOutput(TrajectoryOutput&&) noexcept;

  bool enabled() const { return enabled_; }
  // One frame; `step` (default: the frame index) is the H5MD step and the LAMMPS TIMESTEP.
  void append(const Snapshot& snap);
  void append(const Snapshot& snap, int64_t step);
  // Publishes every file (rename of the .part files). Idempotent.
  void close();
  // The final paths of the files this output writes.
  std::vector<std::filesystem::path> files() const;

 private:
  bool enabled_ = false, closed_ = false;
  std::size_t n_ = 0;
  std::size_t frames_ = 0;
  std::unique_ptr<H5mdWriter> h5md_;
  std::filesystem::path xyz_, lammps_;  // empty when not written
};

}  // namespace grangas
