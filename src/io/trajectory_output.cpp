// io/trajectory_output.cpp — dispatch of the run's snapshots to the trajectory formats.
#include "io/trajectory_output.hpp"

#include <fstream>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/build_info.hpp"
#include "io/h5md.hpp"
#include "io/xyz_dump.hpp"


namespace grangas {
namespace {

std::filesystem::path part(std::filesystem::path p) {
  p += ".part";
  return p;
}

// Cuts the text trajectory `final`.part after its first `keep` frames of `lines` lines each
// (taking back a published `final` that has no .part, as H5mdWriter::resume does).
void keep_text_frames(const std::filesystem::path& final, std::size_t lines, std::size_t keep) {
  const std::filesystem::path file = part(final);
  if (!std::filesystem::exists(file) && std::filesystem::exists(final))
    std::filesystem::rename(final, file);
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot continue the trajectory: " + file.string() + " is missing");
  std::string line;
  std::size_t bytes = 0;
  for (std::size_t k = 0; k < lines * keep; ++k) {
    if (!std::getline(in, line) || in.eof())
      throw std::runtime_error("cannot continue the trajectory: " + file.string() +
                               " holds fewer than " + std::to_string(keep) + " frames");
    bytes += line.size() + 1;
  }
  in.close();
  std::filesystem::resize_file(file, bytes);
}

}  // namespace

TrajectoryOutput::TrajectoryOutput(const OutputConfig& output, const std::filesystem::path& dir,
                                   double box_length, std::size_t n_particles,
                                   const std::string& config_toml, std::size_t keep_frames)
    : enabled_(output.snapshots), n_(n_particles), frames_(keep_frames) {
  if (!enabled_) return;
  const std::string& f = output.snapshot_format;
  const std::filesystem::path h5 = dir / "trajectory.h5";
  if ((f == "h5md" || f == "all") && keep_frames == 0)
    h5md_ = std::make_unique<H5mdWriter>(h5, box_length, n_particles, creator_version(), config_toml);
  if ((f == "h5md" || f == "all") && keep_frames > 0)
    h5md_ =
        std::make_unique<H5mdWriter>(H5mdWriter::resume(h5, box_length, n_particles, keep_frames));
  if (f == "extxyz" || f == "all") xyz_ = dir / "trajectory.xyz";
  if (f == "lammps" || f == "all") lammps_ = dir / "trajectory.lammpsdump";
  // Lines per frame: extended XYZ N + 2, LAMMPS dump N + 9 (io/xyz_dump.hpp).
  for (auto [p, lines] : {std::pair{&xyz_, n_ + 2}, {&lammps_, n_ + 9}}) {
    if (p->empty()) continue;
    if (keep_frames == 0) {
      write_extxyz(part(*p), {}, false);  // empty; a stale .part of an earlier attempt goes
    } else {
      keep_text_frames(*p, lines, keep_frames);
    }
  }
}

TrajectoryOutput::~TrajectoryOutput() = default;  // unpublished .part files stay
TrajectoryOutput::TrajectoryOutput(TrajectoryOutput&&) noexcept = default;

void TrajectoryOutput::append(const Snapshot& snap) {
  append(snap, int64_t(frames_));
}

void TrajectoryOutput::append(const Snapshot& snap, int64_t step) {
  if (!enabled_) return;
  if (closed_) throw std::logic_error("TrajectoryOutput: append after close");
  if (h5md_) h5md_->append(snap, step);
  const std::span<const Snapshot> one(&snap, 1);
  if (!xyz_.empty()) write_extxyz(part(xyz_), one, true);
  if (!lammps_.empty()) write_lammps_dump(part(lammps_), one, true, step);
  ++frames_;
}

void TrajectoryOutput::close() {
  if (!enabled_ || closed_) return;
  closed_ = true;
  if (h5md_) h5md_->close();
  for (const auto* p : {&xyz_, &lammps_})
    if (!p->empty()) publish_file(part(*p), *p);
}

std::vector<std::filesystem::path> TrajectoryOutput::files() const {
  std::vector<std::filesystem::path> out;
  if (h5md_) out.push_back(h5md_->path());
  for (const auto* p : {&xyz_, &lammps_})
    if (!p->empty()) out.push_back(*p);
  return out;
}

}  // namespace grangas
