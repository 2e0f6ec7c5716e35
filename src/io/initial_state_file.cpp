// io/initial_state_file.cpp — system.initial: one frame of H5MD or extended XYZ, checked (see
// initial_state_file.hpp).
#include "io/initial_state_file.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/error_text.hpp"
#include "io/h5md.hpp"
#include "io/initial_species.hpp"
#include "io/particle_check.hpp"

namespace grangas {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw InputError(fmt::format("system.initial '{}': {}", quote_value(path), why));
}

std::size_t pick_frame(const std::string& path, long long frame, std::size_t frames) {
  if (frames == 0) fail(path, "holds no frames");
  const long long f = frame < 0 ? static_cast<long long>(frames) + frame : frame;
  if (f < 0 || f >= static_cast<long long>(frames))
    fail(path, fmt::format("has no frame {} (it holds {} frames: 0..{}, or -1 for the last)", frame,
                           frames, frames - 1));
  return static_cast<std::size_t>(f);
}

// HDF5 prints its error stack to stderr by default; the refusal is our one line instead.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

InitialState read_h5md(const std::string& path, long long frame, FileSpecies& fs) {
  InitialState s;
  s.path = path;
  const QuietHdf5 quiet;
  try {
    H5mdReader r(path);
    s.frame = pick_frame(path, frame, r.frames());
    const Snapshot snap = r.read(s.frame);
    s.time = snap.time;
    s.box_length = r.box_length();
    const std::size_t n = snap.id.size();
    s.pos.assign(n, Vec3{});
    s.vel.assign(n, Vec3{});
    std::vector<char> seen(n, 0);
    fs.given = snap.has_species();
    if (fs.given) {
      fs.of.assign(n, 0);
      for (std::size_t k = 0; k < snap.species_diameter.size(); ++k)
        fs.name.push_back(species_label(snap, k));
      fs.diameter = snap.species_diameter;
      fs.mass = snap.species_mass;
    }
    for (std::size_t k = 0; k < n; ++k) {
      const uint32_t id = snap.id[k];
      if (id >= n || seen[id]) fail(path, "its particle ids are not 0..N-1, each once");
      seen[id] = 1;
      s.pos[id] = snap.pos[k];
      s.vel[id] = snap.vel[k];
      if (fs.given) fs.of[id] = snap.species[k];
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    fail(path, e.what());
  }
  return s;
}

// The value of key="..." (or key=word) in an extended-XYZ comment line.
std::optional<std::string> xyz_field(const std::string& line, const std::string& key) {
  for (std::size_t at = line.find(key + "="); at != std::string::npos;
       at = line.find(key + "=", at + 1)) {
    if (at > 0 && line[at - 1] != ' ' && line[at - 1] != '\t') continue;
    std::size_t b = at + key.size() + 1;
    if (b < line.size() && line[b] == '"') {
      const std::size_t e = line.find('"', b + 1);
      if (e == std::string::npos) return std::nullopt;
      return line.substr(b + 1, e - b - 1);
    }
    const std::size_t e = line.find_first_of(" \t", b);
    return line.substr(b, e == std::string::npos ? std::string::npos : e - b);
  }
  return std::nullopt;
}

// Columns of pos and of velo (or of ASE's momenta, with masses if present: what grangas writes),
// of the species (species:S:1) and of the radius in the Properties field (name:type:count
// triples).
void xyz_columns(const std::string& path, const std::string& props, int& pos, int& vel, int& mom,
                 int& mass, int& species, int& radius) {
  std::vector<std::string> parts;
  std::stringstream ss(props);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
  if (parts.size() % 3 != 0) fail(path, "its Properties field is not name:type:count triples");
  pos = vel = mom = mass = species = radius = -1;
  int col = 0;
  for (std::size_t k = 0; k < parts.size(); k += 3) {
    const int count = std::atoi(parts[k + 2].c_str());
    if (parts[k] == "species" && parts[k + 1] == "S" && count == 1) species = col;
    if (parts[k] == "radius" && count == 1) radius = col;
    if (parts[k] == "pos" && count == 3) pos = col;
    if ((parts[k] == "velo" || parts[k] == "vel" || parts[k] == "velocities") && count == 3)
      vel = col;
    if (parts[k] == "momenta" && count == 3) mom = col;
    if (parts[k] == "masses" && count == 1) mass = col;
    col += count;
  }
  if (vel < 0)
    vel = mom;
  else
    mom = -1;
  if (pos < 0 || vel < 0)
    fail(path, "its Properties give no pos:R:3 and velo:R:3 (or momenta:R:3) columns");
}

double xyz_box(const std::string& path, const std::string& comment) {
  const auto lattice = xyz_field(comment, "Lattice");
  if (!lattice) fail(path, "its comment line has no Lattice=\"...\" (the periodic box)");
  std::stringstream ss(*lattice);
  std::vector<double> m;
  for (double x; ss >> x;) m.push_back(x);
  if (m.size() != 9) fail(path, "its Lattice is not 9 numbers");
  const bool cube = m[0] > 0 && m[0] == m[4] && m[0] == m[8] && m[1] == 0 && m[2] == 0 &&
                    m[3] == 0 && m[5] == 0 && m[6] == 0 && m[7] == 0;
  if (!cube) fail(path, "its Lattice is not a cube diag(L, L, L) (box mismatch)");
  return m[0];
}

InitialState read_xyz(const std::string& path, long long frame, FileSpecies& fs) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot be opened");
  // Frame offsets first (the default is the last frame).
  std::vector<std::streampos> starts;
  std::string line;
  for (;;) {
    const std::streampos at = in.tellg();
    if (!std::getline(in, line)) break;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    char* end = nullptr;
    const long long n = std::strtoll(line.c_str(), &end, 10);
    if (n < 1 || (*end != '\0' && *end != '\r' && *end != ' '))
      fail(path, fmt::format("frame {} does not start with a particle count", starts.size()));
    starts.push_back(at);
    for (long long k = 0; k <= n; ++k) {
      if (!std::getline(in, line))
        fail(path, fmt::format("is truncated: frame {} declares {} particles but ends after {}",
                               starts.size() - 1, n, std::max(0LL, k - 1)));
    }
  }
  InitialState s;
  s.path = path;
  s.frame = pick_frame(path, frame, starts.size());
  in.clear();
  in.seekg(starts[s.frame]);
  std::getline(in, line);
  const std::size_t n = std::stoull(line);
  std::string comment;
  std::getline(in, comment);
  s.box_length = xyz_box(path, comment);
  int pc = -1, vc = -1, mc = -1, mass_c = -1, sc = -1, rc = -1;
  xyz_columns(path, xyz_field(comment, "Properties").value_or("species:S:1:pos:R:3"), pc, vc, mc,
              mass_c, sc, rc);
  // Species by first appearance; a species' mass and radius are those of its first particle,
  // and every other particle of it must agree (grangas's species are identical spheres).
  fs.given = sc >= 0;
  if (fs.given) fs.of.resize(n);
  auto species_of = [&](const std::string& name, double mass, double diameter, std::size_t row) {
    std::size_t k = 0;
    while (k < fs.name.size() && fs.name[k] != name) ++k;
    if (k == fs.name.size()) {
      if (k == 64) fail(path, "holds more than 64 species");
      fs.name.push_back(name), fs.mass.push_back(mass), fs.diameter.push_back(diameter);
    } else if (!(mass == fs.mass[k] || (std::isnan(mass) && std::isnan(fs.mass[k]))) ||
               !(diameter == fs.diameter[k] ||
                 (std::isnan(diameter) && std::isnan(fs.diameter[k])))) {
      fail(path, fmt::format("row {} of frame {} gives species '{}' another mass or radius than "
                             "its first particle (grangas's species are identical spheres)",
                             row, s.frame, quote_value(name)));
    }
    fs.of[row] = uint8_t(k);
  };
  if (const auto t = xyz_field(comment, "Time")) s.time = std::strtod(t->c_str(), nullptr);
  s.pos.resize(n);
  s.vel.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::getline(in, line);
    std::stringstream row(line);
    std::vector<std::string> cols;
    for (std::string w; row >> w;) cols.push_back(w);
    if (int(cols.size()) < std::max({pc + 3, vc + 3, mass_c + 1, sc + 1, rc + 1}))
      fail(path, fmt::format("row {} of frame {} has {} columns", i, s.frame, cols.size()));
    // momenta / mass (m = 1 in grangas's one-species files, so the velocities come back bit
    // for bit; a mixture's m v / m is v to within a rounding, exactly for m a power of 2)
    const double m = (mc >= 0 && mass_c >= 0) ? std::strtod(cols[mass_c].c_str(), nullptr) : 1.0;
    if (fs.given)
      species_of(cols[sc], mass_c >= 0 ? std::strtod(cols[mass_c].c_str(), nullptr) : NAN,
                 rc >= 0 ? 2 * std::strtod(cols[rc].c_str(), nullptr) : NAN, i);
    for (int k = 0; k < 3; ++k) {
      s.pos[i][k] = std::strtod(cols[pc + k].c_str(), nullptr);
      s.vel[i][k] = std::strtod(cols[vc + k].c_str(), nullptr) / m;
    }
  }
  return s;
}

void check_state(InitialState& s, const FileSpecies& fs, const RunSpecies& run) {
  const std::vector<double> radius = resolve_initial_species(s, fs, run);
  // The one check of handed-in particles (io/particle_check.hpp); this file's are wrapped.
  if (const auto problem = particle_problem(
          s.pos, s.vel, s.box_length, {.wrap = true, .radius = radius.empty() ? nullptr : &radius}))
    fail(s.path, fmt::format("{} (frame {})", *problem, s.frame));
}

}  // namespace

InitialSpec parse_initial_spec(const std::string& spec) {
  InitialSpec out;
  out.path = spec;
  const std::size_t colon = spec.rfind(':');
  if (colon != std::string::npos && colon + 1 < spec.size()) {
    const std::string tail = spec.substr(colon + 1);
    const std::size_t digits = tail[0] == '-' ? 1 : 0;
    if (tail.size() > digits && std::all_of(tail.begin() + long(digits), tail.end(),
                                            [](char c) { return std::isdigit(c); })) {
      out.path = spec.substr(0, colon);
      try {
        out.frame = std::stoll(tail);
      } catch (const std::out_of_range&) {
        throw InputError(fmt::format("system.initial = \"{}\": frame {} is out of range",
                                     quote_value(spec), quote_value(tail)));
      }
    }
  }
  if (out.path.empty())
    throw InputError("system.initial = \"" + quote_value(spec) + "\" names no file");
  return out;
}

InitialState read_initial_state(const std::string& spec, const RunSpecies& run) {
  const InitialSpec sp = parse_initial_spec(spec);
  std::error_code ec;
  if (std::filesystem::is_directory(sp.path, ec)) fail(sp.path, "is a directory, not a file");
  if (!std::filesystem::is_regular_file(sp.path, ec))
    fail(sp.path, std::filesystem::exists(sp.path, ec) ? "is not a regular file" : "no such file");
  std::ifstream probe(sp.path, std::ios::binary);
  char magic[8] = {};
  probe.read(magic, 8);
  const bool hdf5 = probe.gcount() == 8 && std::string(magic, 8) == "\x89HDF\r\n\x1a\n";
  const std::string ext = std::filesystem::path(sp.path).extension().string();
  if (!hdf5 && (ext == ".h5" || ext == ".hdf5" || ext == ".h5md"))
    fail(sp.path, "is not an HDF5 file (truncated or damaged?)");
  FileSpecies fs;
  InitialState s = hdf5 ? read_h5md(sp.path, sp.frame, fs) : read_xyz(sp.path, sp.frame, fs);
  check_state(s, fs, run);
  return s;
}

}  // namespace grangas
