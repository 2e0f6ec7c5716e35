// io/xyz_dump.cpp — extended XYZ and LAMMPS text dumps of Snapshots (formats: io/xyz_dump.hpp).
#include "io/xyz_dump.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/snapshot_order.hpp"
#include "io/snapshot_species.hpp"

namespace grangas {
namespace {

void check(const Snapshot& snap) {
  if (snap.vel.size() != snap.pos.size() || (!snap.id.empty() && snap.id.size() != snap.pos.size()))
    throw std::invalid_argument("trajectory text: pos, vel and id of a snapshot differ in size");
  check_snapshot_species(snap);
}

// x y z <middle> vx vy vz <last> of particle i, numbers as shortest round-trip text.
void put_row(fmt::memory_buffer& out, const Snapshot& s, std::size_t i, std::string_view middle,
             std::string_view last) {
  const Vec3 &p = s.pos[i], &v = s.vel[i];
  fmt::format_to(std::back_inserter(out), "{} {} {}{} {} {} {}{}\n", p.x, p.y, p.z, middle, v.x,
                 v.y, v.z, last);
}

// Appends `text` to `path` (O_APPEND, created 0666 & ~umask) and fsyncs it.
void append_file(const std::filesystem::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
  auto fail = [&](const char* step) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    throw std::system_error(err, std::generic_category(),
                            fmt::format("cannot append to '{}' ({})", path.string(), step));
  };
  if (fd < 0) fail("open");
  std::string_view rest = text;
  while (!rest.empty()) {
    const ssize_t n = ::write(fd, rest.data(), rest.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("write");
    rest.remove_prefix(std::size_t(n));
  }
  if (::fsync(fd) != 0) fail("fsync");
  if (::close(fd) != 0) {
    throw std::system_error(errno, std::generic_category(),
                            fmt::format("cannot append to '{}' (close)", path.string()));
  }
}

void emit(const std::filesystem::path& path, const std::string& text, bool append) {
  if (append) {
    append_file(path, text);
  } else {
    write_file_atomic(path, text);
  }
}

}  // namespace

std::string extxyz_frame(const Snapshot& snap) {
  check(snap);
  const double L = snap.box_length;
  const bool mix = snap.has_species();
  fmt::memory_buffer out;
  // A mixture adds the column radius (sigma_s / 2, OVITO's Radius); the one-species gas keeps
  // its columns and bytes.
  fmt::format_to(std::back_inserter(out),
                 "{}\nLattice=\"{} 0 0 0 {} 0 0 0 {}\" "
                 "Properties=species:S:1:pos:R:3:masses:R:1:momenta:R:3{} Time={} pbc=\"T T T\"\n",
                 snap.pos.size(), L, L, L, mix ? ":radius:R:1" : "", snap.time);
  std::vector<std::string> names;
  for (std::size_t s = 0; s < snap.species_diameter.size(); ++s)
    names.push_back(species_label(snap, s));
  for (std::size_t i : id_order(snap.id, snap.pos.size())) {
    if (!mix) {
      fmt::format_to(std::back_inserter(out), "X ");
      put_row(out, snap, i, " 1", "");  // m = 1: the momenta are the velocities
      continue;
    }
    // ASE's momenta are m v (its get_velocities() divides by the masses again).
    const uint8_t s = snap.species[i];
    const double m = snap.species_mass[s];
    const Vec3 &p = snap.pos[i], &v = snap.vel[i];
    fmt::format_to(std::back_inserter(out), "{} {} {} {} {} {} {} {} {}\n", names[s], p.x, p.y, p.z,
                   m, m * v.x, m * v.y, m * v.z, 0.5 * snap.species_diameter[s]);
  }
  return fmt::to_string(out);
}

std::string lammps_frame(const Snapshot& snap, int64_t step) {
  check(snap);
  const double L = snap.box_length;
  const bool mix = snap.has_species();
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out),
                 "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp pp pp\n"
                 "0 {}\n0 {}\n0 {}\nITEM: ATOMS id type x y z vx vy vz radius {}v_time\n",
                 step, snap.pos.size(), L, L, L, mix ? "mass " : "");
  // radius sigma / 2: OVITO draws the spheres to size; v_time: the frame's time (a column, as
  // `dump custom ... v_time` writes it: an ITEM: TIME block breaks MDAnalysis 2.4, see above).
  // A mixture's type is its species + 1 (LAMMPS types are 1-based), with its mass.
  const std::string last = fmt::format(" 0.5 {}", snap.time);
  for (std::size_t i : id_order(snap.id, snap.pos.size())) {
    const uint64_t id = snap.id.empty() ? i : snap.id[i];
    if (!mix) {
      fmt::format_to(std::back_inserter(out), "{} 1 ", id + 1);  // LAMMPS ids are 1-based
      put_row(out, snap, i, "", last);
      continue;
    }
    const uint8_t s = snap.species[i];
    fmt::format_to(std::back_inserter(out), "{} {} ", id + 1, s + 1);
    put_row(
        out, snap, i, "",
        fmt::format(" {} {} {}", 0.5 * snap.species_diameter[s], snap.species_mass[s], snap.time));
  }
  return fmt::to_string(out);
}

void write_extxyz(const std::filesystem::path& path, std::span<const Snapshot> snaps, bool append) {
  std::string text;
  for (const Snapshot& s : snaps) text += extxyz_frame(s);
  emit(path, text, append);
}

void write_lammps_dump(const std::filesystem::path& path, std::span<const Snapshot> snaps,
                       bool append, int64_t first_step) {
  std::string text;
  for (std::size_t k = 0; k < snaps.size(); ++k)
    text += lammps_frame(snaps[k], first_step + int64_t(k));
  emit(path, text, append);
}

}  // namespace grangas
