// io/h5md_reader.cpp — H5mdReader: frames of an H5MD trajectory back as Snapshots (for
// `grangas analyze`). Reads grangas's own layout (io/h5md.hpp) and, more loosely, any H5MD 1.x
// file whose first particles group has position and velocity elements in a cubic box.
#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "io/h5_file.hpp"
#include "io/h5md.hpp"

namespace grangas {

using h5::Handle;
using namespace h5;

struct H5mdReader::Impl {
  std::string path;
  Handle file;
  std::string group;  // "particles/<name>"
  std::size_t frames = 0, n = 0;
  double box_length = 0;
  std::vector<uint32_t> ids;
  std::vector<double> time;
  std::vector<int64_t> step;
  // A mixture's species (empty: none in the file): per row (id order), and per species.
  std::vector<uint8_t> species;
  std::vector<std::string> species_name;
  std::vector<double> species_diameter, species_mass;

  void read_species();
  void put_species(Snapshot& snap) const {
    snap.species = species;
    snap.species_name = species_name;
    snap.species_diameter = species_diameter;
    snap.species_mass = species_mass;
  }

  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("'" + path + "' is not a readable H5MD trajectory: " + why);
  }
  int64_t loc() const { return file.get(); }
};

namespace {

// The first member of /particles (H5MD allows any name; grangas writes "all").
std::string first_particles_group(int64_t file) {
  Handle g(H5Gopen2(file, "particles", H5P_DEFAULT), Handle::Kind::Group);
  if (g.get() < 0) return "";
  H5G_info_t info;
  if (H5Gget_info(g.get(), &info) < 0 || info.nlinks == 0) return "";
  const ssize_t len =
      H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, 0, nullptr, 0, H5P_DEFAULT);
  if (len <= 0) return "";
  std::string name(std::size_t(len) + 1, '\0');
  H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, 0, name.data(), name.size(),
                     H5P_DEFAULT);
  name.resize(std::size_t(len));
  return "particles/" + name;
}

}  // namespace

// The time-independent species, mass and diameter elements (grangas writes them for a mixture,
// io/h5md.cpp). Species are numbered by their values in increasing order; an Enumeration's
// member names name them (every member counts, even one no particle has), a plain Integer
// element's are A, B, ... Particles of one species must share one diameter and one mass
// (grangas's species are identical spheres); a missing mass or diameter is 1.
void H5mdReader::Impl::read_species() {
  const std::string sp = group + "/species";
  if (!exists(loc(), sp)) return;
  if (H5Oexists_by_name(loc(), (sp + "/value").c_str(), H5P_DEFAULT) > 0)
    fail("its species element is time-dependent (grangas reads a fixed species per particle)");
  std::vector<std::pair<int64_t, std::string>> members;
  const std::vector<int64_t> label = read_labels(loc(), sp, members);
  if (label.size() != n) fail("species has " + std::to_string(label.size()) + " entries, not N");
  std::vector<int64_t> values;
  for (const auto& [v, name] : members) values.push_back(v);
  values.insert(values.end(), label.begin(), label.end());
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  if (values.size() > 64)
    fail("it holds " + std::to_string(values.size()) + " species (at most 64)");
  auto index = [&](int64_t v) {
    return std::size_t(std::lower_bound(values.begin(), values.end(), v) - values.begin());
  };
  const std::size_t k = values.size();
  species_name.assign(k, "");
  for (const auto& [v, name] : members) species_name[index(v)] = name;
  if (members.empty()) species_name.clear();  // A, B, ... (core/snapshot.hpp)
  species.resize(n);
  for (std::size_t i = 0; i < n; ++i) species[i] = uint8_t(index(label[i]));
  auto per_species = [&](const char* leaf, std::vector<double>& out) {
    out.assign(k, 1.0);
    const std::string path = group + "/" + leaf;
    if (!exists(loc(), path)) return;
    if (H5Oexists_by_name(loc(), (path + "/value").c_str(), H5P_DEFAULT) > 0)
      fail(std::string("its ") + leaf + " element is time-dependent");
    const std::vector<double> x = read_f64(loc(), path);
    if (x.size() != n)
      fail(std::string(leaf) + " has " + std::to_string(x.size()) + " entries, not N");
    std::vector<char> seen(k, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const uint8_t s = species[i];
      if (!seen[s]) {
        out[s] = x[i], seen[s] = 1;
      } else if (!(x[i] == out[s])) {
        fail(
            fmt::format("particles of one species have {}s {} and {} (grangas's species are "
                        "identical spheres)",
                        leaf, out[s], x[i]));
      }
    }
  };
  per_species("diameter", species_diameter);
  per_species("mass", species_mass);
}

H5mdReader::H5mdReader(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path.string();
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("no file '" + m.path + "'");
  h5::quiet();
  if (H5Fis_hdf5(m.path.c_str()) <= 0) m.fail("not an HDF5 file");
  m.file = Handle(H5Fopen(m.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), Handle::Kind::File);
  if (m.file.get() < 0) m.fail("HDF5 cannot open it");
  if (!exists(m.loc(), "h5md")) m.fail("no /h5md group");
  m.group = first_particles_group(m.loc());
  if (m.group.empty()) m.fail("no /particles group");
  const std::string pos = m.group + "/position/value", vel = m.group + "/velocity/value";
  if (!exists(m.loc(), pos) || !exists(m.loc(), vel)) m.fail("no position and velocity values");
  const std::vector<uint64_t> d = dims(m.loc(), pos);
  if (d.size() != 3 || d[2] != 3) m.fail("position/value is not [frames x N x 3]");
  if (dims(m.loc(), vel) != d) m.fail("velocity/value and position/value differ in shape");
  m.frames = d[0], m.n = d[1];

  // The box: time-dependent edges (grangas, MDAnalysis) or a fixed [3] / [3 x 3] dataset.
  const std::string edges = m.group + "/box/edges";
  std::vector<double> e;
  if (exists(m.loc(), edges + "/value")) {
    if (m.frames > 0) e = read_row_f64(m.loc(), edges + "/value", 0);
  } else if (exists(m.loc(), edges)) {
    e = read_f64(m.loc(), edges);
  } else {
    m.fail("no box/edges (grangas needs the periodic box)");
  }
  if (e.size() == 9) e = {e[0], e[4], e[8]};
  if (m.frames > 0 && (e.size() != 3 || !(e[0] > 0) || e[0] != e[1] || e[0] != e[2]))
    m.fail("the box is not a cube");
  m.box_length = e.empty() ? 0 : e[0];

  const std::string id = m.group + "/id";
  if (exists(m.loc(), id) && dims(m.loc(), id).size() == 1) {
    for (int64_t x : read_i64(m.loc(), id)) {
      if (x < 0 || x > int64_t(UINT32_MAX)) m.fail("an id does not fit 32 bits");
      m.ids.push_back(uint32_t(x));
    }
    if (m.ids.size() != m.n) m.fail("id has " + std::to_string(m.ids.size()) + " entries");
  } else {
    for (std::size_t i = 0; i < m.n; ++i) m.ids.push_back(uint32_t(i));
  }
  // step and time of the position element. H5MD 1.1 also allows scalar ones (equal spacing):
  // then value k is k * spacing (the `offset` attribute is not read; grangas does not write it).
  auto axis = [&](const std::string& name, auto& v, auto read) {
    const std::string path = m.group + "/position/" + name;
    if (exists(m.loc(), path)) {
      const bool scalar = dims(m.loc(), path).empty();
      v = read(m.loc(), path);
      if (scalar && !v.empty()) {
        const auto spacing = v[0];
        v.resize(m.frames);
        for (std::size_t k = 0; k < m.frames; ++k) v[k] = spacing * decltype(spacing)(k);
      }
    }
    v.resize(m.frames);  // missing entries read as 0
  };
  axis("time", m.time, read_f64);
  axis("step", m.step, read_i64);
  m.read_species();
}

H5mdReader::~H5mdReader() = default;
H5mdReader::H5mdReader(H5mdReader&&) noexcept = default;

std::size_t H5mdReader::frames() const {
  return impl_->frames;
}
std::size_t H5mdReader::n_particles() const {
  return impl_->n;
}
double H5mdReader::box_length() const {
  return impl_->box_length;
}
const std::vector<uint32_t>& H5mdReader::ids() const {
  return impl_->ids;
}

int64_t H5mdReader::step(std::size_t frame) const {
  if (frame >= impl_->frames)
    throw std::out_of_range("H5mdReader: no frame " + std::to_string(frame));
  return impl_->step[frame];
}

Snapshot H5mdReader::read(std::size_t frame) const {
  const Impl& m = *impl_;
  if (frame >= m.frames)
    throw std::out_of_range("H5mdReader: frame " + std::to_string(frame) + " of " +
                            std::to_string(m.frames) + " in '" + m.path + "'");
  Snapshot snap;
  snap.time = m.time[frame];
  snap.box_length = m.box_length;
  // Time-dependent edges: every frame's box must be frame 0's (a fixed cube, the file's L).
  const std::string edges = m.group + "/box/edges/value";
  if (exists(m.loc(), edges)) {
    std::vector<double> e = read_row_f64(m.loc(), edges, frame);
    if (e.size() == 9) e = {e[0], e[4], e[8]};
    if (e.size() != 3 || !(e[0] == m.box_length && e[1] == m.box_length && e[2] == m.box_length))
      m.fail("frame " + std::to_string(frame) + " has box edges (" +
             (e.empty() ? std::string() : std::to_string(e[0])) + ", ...), not frame 0's cube of " +
             std::to_string(m.box_length));
  }
  if (!std::isfinite(snap.time))
    m.fail("frame " + std::to_string(frame) + " has a time that is not finite");
  snap.id = m.ids;
  m.put_species(snap);
  for (auto [name, out] :
       {std::pair{"/position/value", &snap.pos}, {"/velocity/value", &snap.vel}}) {
    const std::vector<double> row = read_row_f64(m.loc(), m.group + name, frame);
    out->resize(m.n);
    for (std::size_t i = 0; i < m.n; ++i) (*out)[i] = {row[3 * i], row[3 * i + 1], row[3 * i + 2]};
  }
  return snap;
}

Snapshot H5mdReader::read_engine_order(std::size_t frame) const {
  const Impl& m = *impl_;
  Snapshot sorted = read(frame);
  const std::string eo = m.group + "/engine_order/value";
  if (!exists(m.loc(), eo)) return sorted;
  const std::vector<double> order = read_row_f64(m.loc(), eo, frame);  // uint32, exact
  if (order.size() != m.n) m.fail("engine_order/value is not [frames x N]");
  Snapshot snap;
  snap.time = sorted.time;
  snap.box_length = sorted.box_length;
  snap.id.resize(m.n);
  snap.pos.resize(m.n);
  snap.vel.resize(m.n);
  m.put_species(snap);
  std::vector<char> seen(m.n, 0);  // each row once: a repeated id would measure a particle twice
  for (std::size_t j = 0; j < m.n; ++j) {
    if (!(order[j] >= 0 && order[j] <= double(UINT32_MAX) && order[j] == std::floor(order[j])))
      m.fail("engine_order holds " + std::to_string(order[j]) + ", not an id");
    const auto id = uint32_t(order[j]);
    // Row of `id` in the id-sorted arrays: the id itself when ids are 0..N-1.
    std::size_t row = id;
    if (row >= m.n || m.ids[row] != id) {
      const auto it = std::lower_bound(m.ids.begin(), m.ids.end(), id);
      if (it == m.ids.end() || *it != id) m.fail("engine_order names an unknown id");
      row = std::size_t(it - m.ids.begin());
    }
    if (seen[row])
      m.fail("engine_order of frame " + std::to_string(frame) + " names id " + std::to_string(id) +
             " twice");
    seen[row] = 1;
    snap.id[j] = id;
    snap.pos[j] = sorted.pos[row];
    snap.vel[j] = sorted.vel[row];
    if (!m.species.empty()) snap.species[j] = m.species[row];
  }
  return snap;
}

}  // namespace grangas
