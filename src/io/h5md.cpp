// io/h5md.cpp — H5mdWriter: H5MD 1.1 trajectory written to <path>.part, renamed on close().
// The file is first laid out empty (create_skeleton), then opened for appending, which is also
// how an interrupted run's .part is continued after its checkpoint (resume).
// Layout and failure behaviour: io/h5md.hpp and docs/formats.md.
#include "io/h5md.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include "io/atomic_file.hpp"
#include "io/h5_file.hpp"
#include "io/snapshot_order.hpp"
#include "io/snapshot_species.hpp"

namespace grangas {

using h5::Handle;
using namespace h5;

namespace {

// The path of `leaf` in grangas's particles group.
std::string all(const std::string& leaf) {
  return "particles/all/" + leaf;
}
// ~1 MiB of a [frames x N x 3] float64 value per chunk: one frame, up to 43690 particles.
constexpr hsize_t kChunkParticles = (1u << 20) / (3 * sizeof(double));
// The datasets that grow by one row per frame (step and time are shared by hard links).
constexpr const char* kGrowing[] = {"position/step",  "position/time",  "box/edges/value",
                                    "position/value", "velocity/value", "engine_order/value"};
constexpr int kNGrowing = 6;

// H5MD's author is the person who ran the simulation (the creator is the program): the real
// name of the account (GECOS up to the first comma), else its login, else $USER.
std::string author_name() {
  passwd pw{}, *found = nullptr;
  std::vector<char> buf(16384);
  if (getpwuid_r(getuid(), &pw, buf.data(), buf.size(), &found) == 0 && found != nullptr) {
    const std::string gecos = pw.pw_gecos ? pw.pw_gecos : "";
    const std::string real = gecos.substr(0, gecos.find(','));
    if (!real.empty()) return real;
    if (pw.pw_name && *pw.pw_name) return pw.pw_name;
  }
  const char* user = std::getenv("USER");
  return user && *user ? user : "unknown";
}

// Disk space reserved before each frame (h5::reserve_space): the frame's raw data and this
// much for the metadata HDF5 writes with it (chunk index nodes, object headers: a few kB).
constexpr uint64_t kMetadataReserve = 64 << 10;

// Frees the blocks reserved past the end of `file` (best effort: they only cost disk space).
void release_reserve(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  struct stat st {};
  if (::fstat(fd, &st) == 0)
    (void)::fallocate(fd, FALLOC_FL_PUNCH_HOLE | FALLOC_FL_KEEP_SIZE, st.st_size, off_t(1) << 40);
  ::close(fd);
}

// The bytes of the empty H5MD file: metadata, box, extendable elements, parameters.
std::string create_skeleton(const std::filesystem::path& part, std::size_t n,
                            const std::string& creator_version, const std::string& config_toml) {
  h5::File f(part.string());
  attr_ints(f.group("h5md"), "version", {1, 1});
  attr_strings(f.group("h5md/author"), "name", {author_name()});
  attr_strings(f.group("h5md/creator"), "name", {"grangas"});
  attr_strings(f.group("h5md/creator"), "version", {creator_version});
  const int64_t box = f.group(all("box"));
  attr_ints(box, "dimension", {3});
  attr_strings(box, "boundary", {"periodic", "periodic", "periodic"});
  const int64_t pos = f.group(all("position"));
  create_extendable(pos, "step", H5T_STD_I64LE, {}, 1024, {});
  create_extendable(pos, "time", H5T_IEEE_F64LE, {}, 1024, {});
  const hsize_t chunk_n = std::min<hsize_t>(n, kChunkParticles);
  create_extendable(pos, "value", H5T_IEEE_F64LE, {n, 3}, 1, {chunk_n, 3});
  create_extendable(f.group(all("velocity")), "value", H5T_IEEE_F64LE, {n, 3}, 1, {chunk_n, 3});
  create_extendable(f.group(all("box/edges")), "value", H5T_IEEE_F64LE, {3, 3}, 64, {3, 3});
  // The ids in the engine's (spatial) array order, so that `grangas analyze` can replay the
  // frames in the order the run's samplers summed them: the same numbers bit for bit.
  create_extendable(f.group(all("engine_order")), "value", H5T_STD_U32LE, {n}, 1,
                    {std::min<hsize_t>(n, 4 * kChunkParticles)});
  f.attr_string(all("engine_order"), "quantity",
                "id of the particle at each index of the engine's arrays (grangas extension)");
  // One step and one time dataset for all three elements (hard links).
  for (const char* el : {"velocity", "box/edges", "engine_order"}) {
    for (const char* leaf : {"step", "time"}) {
      const std::string src = all(std::string("position/") + leaf),
                        dst = all(std::string(el) + "/" + leaf);
      ensure(H5Lcreate_hard(f.group(""), src.c_str(), f.group(""), dst.c_str(), H5P_DEFAULT,
                            H5P_DEFAULT),
             "link " + dst);
    }
  }
  if (!config_toml.empty()) {
    f.write_string("parameters", "config_toml", config_toml);
    f.attr_string("parameters/config_toml", "quantity", "resolved run configuration (TOML)");
  }
  f.group("parameters");
  f.attr_string("parameters", "units",
                "reduced: length sigma (particle diameter), mass m, velocity sqrt(T0/m), time "
                "sigma sqrt(m/T0); step = data set index");
  return f.close_to_bytes();
}

// A mixture's species as H5MD 1.1 elements (time-independent, rows in id order `order`):
// `species` an Enumeration whose member names are the species' names, `mass` (H5MD's own),
// and `diameter` (a grangas extension under HOOMD's name; H5MD 1.1 has none). A gas without
// species writes none of them, so its files are those of the one-species code.
void write_species(int64_t file, const Snapshot& snap, const std::vector<std::size_t>& order) {
  const std::size_t k = snap.species_diameter.size();
  std::vector<std::string> names;
  for (std::size_t s = 0; s < k; ++s) names.push_back(species_label(snap, s));
  std::vector<int32_t> species(order.size());
  std::vector<double> mass(order.size()), diameter(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const uint8_t s = snap.species[order[i]];
    species[i] = s;
    mass[i] = snap.species_mass[s];
    diameter[i] = snap.species_diameter[s];
  }
  write_fixed_enum(file, all("species"), names, species);
  write_fixed_f64(file, all("mass"), mass);
  write_fixed_f64(file, all("diameter"), diameter);
  Handle d(H5Dopen2(file, all("diameter").c_str(), H5P_DEFAULT), Handle::Kind::Dataset);
  ensure(d.get(), "open " + all("diameter"));
  attr_strings(d.get(), "quantity", {"sphere diameter sigma (grangas extension; GSD's name)"});
}

}  // namespace

struct H5mdWriter::Impl {
  std::filesystem::path path, part;
  double box_length = 0;
  std::size_t n = 0;
  Handle file;
  Handle ds[kNGrowing];       // kGrowing, in that order
  std::vector<uint32_t> ids;  // sorted, fixed by the first frame
  std::size_t frames = 0;
  bool broken = false;     // an append failed half-way: close() must not publish the file
  bool in_memory = false;  // built in memory, written whole by close() (no .part)
  std::string image;       // in memory: the skeleton until open() takes it

  void close_handles() {
    for (Handle& h : ds) h.reset();
    const bool on_disk = file.get() >= 0 && !in_memory;
    if (on_disk) H5Fflush(file.get(), H5F_SCOPE_GLOBAL);
    file.reset();
    if (on_disk) release_reserve(part);
  }

  // Opens the .part (or the image in memory) for appending and cuts every growing dataset to
  // `keep` frames.
  void open(std::size_t keep) {
    h5::quiet();
    if (in_memory) {
      file = open_bytes(image, path.string());
      image.clear();
    } else {
      file = Handle(H5Fopen(part.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), Handle::Kind::File);
      ensure(file.get(), "open " + part.string() + " for appending");
      reserve_space(file.get(), kMetadataReserve, part.string());  // for the cuts below
    }
    for (int k = 0; k < kNGrowing; ++k) {
      const std::string name = all(kGrowing[k]);
      ds[k] = Handle(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT), Handle::Kind::Dataset);
      ensure(ds[k].get(), "open " + name + " in " + part.string());
      std::vector<uint64_t> d = dims(file.get(), name);
      if (d[0] < keep)
        throw std::runtime_error("H5MD: " + part.string() + " holds " + std::to_string(d[0]) +
                                 " frames of " + name + ", fewer than the " + std::to_string(keep) +
                                 " to keep");
      if (k >= 3 && d[1] != n)
        throw std::runtime_error("H5MD: " + part.string() + " has another number of particles");
      d[0] = keep;
      std::vector<hsize_t> hd(d.begin(), d.end());
      ensure(H5Dset_extent(ds[k].get(), hd.data()), "shrink " + name);
    }
    const std::string id = all("id");
    if (keep == 0)  // the time-independent elements come with the first frame
      for (const char* leaf : {"species", "mass", "diameter"})
        if (exists(file.get(), all(leaf)))
          ensure(H5Ldelete(file.get(), all(leaf).c_str(), H5P_DEFAULT), "remove " + all(leaf));
    if (exists(file.get(), id)) {
      if (keep == 0) {
        ensure(H5Ldelete(file.get(), id.c_str(), H5P_DEFAULT), "remove " + id);
      } else {
        for (int64_t x : read_i64(file.get(), id)) ids.push_back(uint32_t(x));
      }
    }
    if (keep > 0 && ids.size() != n)
      throw std::runtime_error("H5MD: " + part.string() + " has no particle ids to continue");
    if (keep > 0 && read_row_f64(file.get(), all("box/edges/value"), 0)[0] != box_length)
      throw std::runtime_error("H5MD: " + part.string() + " has another box");
    frames = keep;
  }
};

H5mdWriter::H5mdWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

std::unique_ptr<H5mdWriter::Impl> H5mdWriter::make_impl(const std::filesystem::path& path, double L,
                                                        std::size_t n) {
  if (!(L > 0) || n == 0)
    throw std::invalid_argument("H5mdWriter: box_length and n_particles must be > 0");
  auto m = std::make_unique<H5mdWriter::Impl>();
  m->path = path;
  m->part = path;
  m->part += ".part";
  m->box_length = L;
  m->n = n;
  return m;
}

H5mdWriter::H5mdWriter(const std::filesystem::path& path, double box_length,
                       std::size_t n_particles, std::string creator_version,
                       const std::string& config_toml)
    : impl_(make_impl(path, box_length, n_particles)) {
  write_file_atomic(impl_->part,
                    create_skeleton(impl_->part, n_particles, creator_version, config_toml));
  impl_->open(0);
}

H5mdWriter H5mdWriter::in_memory(const std::filesystem::path& path, double box_length,
                                 std::size_t n_particles, std::string creator_version,
                                 const std::string& config_toml) {
  std::unique_ptr<Impl> m = make_impl(path, box_length, n_particles);
  m->in_memory = true;
  m->image = create_skeleton(path, n_particles, creator_version, config_toml);
  m->open(0);
  return H5mdWriter(std::move(m));
}

H5mdWriter H5mdWriter::resume(const std::filesystem::path& path, double box_length,
                              std::size_t n_particles, std::size_t keep_frames,
                              std::string creator_version, const std::string& config_toml) {
  std::unique_ptr<Impl> m = make_impl(path, box_length, n_particles);
  // Already published (the run died between close() and its final checkpoint): take it back.
  if (!std::filesystem::exists(m->part) && std::filesystem::exists(path))
    std::filesystem::rename(path, m->part);
  if (keep_frames == 0) {
    try {
      if (std::filesystem::exists(m->part)) {
        m->open(0);
        return H5mdWriter(std::move(m));
      }
    } catch (const std::exception&) {
      m->close_handles();  // damaged: no frame in it is needed, so lay it out anew
    }
    return H5mdWriter(path, box_length, n_particles, std::move(creator_version), config_toml);
  }
  if (!std::filesystem::exists(m->part))
    throw std::runtime_error("H5MD: cannot continue the trajectory: " + m->part.string() +
                             " is missing");
  m->open(keep_frames);
  return H5mdWriter(std::move(m));
}

H5mdWriter::~H5mdWriter() {
  if (impl_) impl_->close_handles();  // leaves the .part: an unfinished trajectory is not published
}

H5mdWriter::H5mdWriter(H5mdWriter&&) noexcept = default;
H5mdWriter& H5mdWriter::operator=(H5mdWriter&&) noexcept = default;

void H5mdWriter::append(const Snapshot& snap) {
  append(snap, int64_t(frames()));
}

void H5mdWriter::append(const Snapshot& snap, int64_t step) {
  Impl& m = *impl_;
  if (m.file.get() < 0) throw std::logic_error("H5mdWriter: append after close");
  if (snap.pos.size() != m.n || snap.vel.size() != m.n ||
      (!snap.id.empty() && snap.id.size() != m.n))
    throw std::invalid_argument("H5mdWriter: snapshot does not have " + std::to_string(m.n) +
                                " particles with positions and velocities");
  if (snap.box_length > 0 && std::abs(snap.box_length - m.box_length) > 1e-12 * m.box_length)
    throw std::invalid_argument("H5mdWriter: snapshot box_length differs from the file's");
  check_snapshot_species(snap);
  const std::vector<std::size_t> order = id_order(snap.id, m.n);
  std::vector<uint32_t> sorted(m.n);
  for (std::size_t i = 0; i < m.n; ++i)
    sorted[i] = snap.id.empty() ? uint32_t(i) : snap.id[order[i]];
  if (m.frames == 0) {
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw std::invalid_argument("H5mdWriter: snapshot ids are not unique");
  } else if (sorted != m.ids) {
    throw std::invalid_argument("H5mdWriter: snapshot ids differ from the first frame's");
  }
  std::vector<double> p(3 * m.n), v(3 * m.n);
  for (std::size_t i = 0; i < m.n; ++i)
    for (int a = 0; a < 3; ++a) {
      p[3 * i + a] = snap.pos[order[i]][a];
      v[3 * i + a] = snap.vel[order[i]][a];
    }
  const double L = m.box_length;
  const double edges[9] = {L, 0, 0, 0, L, 0, 0, 0, L};
  std::vector<uint32_t> engine_order(snap.id);
  if (engine_order.empty())
    for (std::size_t i = 0; i < m.n; ++i) engine_order.push_back(uint32_t(i));
  const void* rows[kNGrowing] = {&step, &snap.time, edges, p.data(), v.data(), engine_order.data()};
  const int64_t types[kNGrowing] = {H5T_NATIVE_INT64,  H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE,
                                    H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, H5T_NATIVE_UINT32};
  // The frame's space first: a full disk is refused here, before HDF5 writes anything. HDF5
  // writes whole chunks, so each dataset's row is rounded up to its chunks (as created above);
  // the first frame also writes the ids (int64).
  if (!m.in_memory) {
    auto chunked = [n = hsize_t(m.n)](hsize_t chunk, std::size_t bytes) {
      const hsize_t c = std::min<hsize_t>(n, chunk);
      return std::size_t((n + c - 1) / c * c) * bytes;
    };
    const std::size_t frame = 2 * chunked(kChunkParticles, 3 * sizeof(double)) +
                              chunked(4 * kChunkParticles, sizeof(uint32_t)) +
                              (m.frames == 0 ? m.n * sizeof(int64_t) : 0) +
                              (m.frames == 0 && snap.has_species() ? m.n * 20 : 0);
    reserve_space(m.file.get(), kMetadataReserve + frame, m.part.string());
  }
  m.broken = true;
  if (m.frames == 0) {
    write_fixed_i64(m.file.get(), all("id"), std::vector<int64_t>(sorted.begin(), sorted.end()));
    m.ids = std::move(sorted);
    if (snap.has_species()) write_species(m.file.get(), snap, order);
  }
  for (int k = 0; k < kNGrowing; ++k)
    append_row(m.ds[k].get(), m.frames, types[k], rows[k], kGrowing[k]);
  // A crashed run then leaves a readable .part with every frame appended so far.
  ensure(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), "flush " + m.part.string());
  m.broken = false;
  ++m.frames;
}

std::size_t H5mdWriter::frames() const {
  return impl_->frames;
}
const std::filesystem::path& H5mdWriter::path() const {
  return impl_->path;
}
const std::filesystem::path& H5mdWriter::part_path() const {
  return impl_->part;
}

void H5mdWriter::close() {
  Impl& m = *impl_;
  if (m.file.get() < 0) return;
  if (m.in_memory && !m.broken) {
    const std::string bytes = file_bytes(m.file.get(), m.path.string());
    m.close_handles();
    write_file_atomic(m.path, bytes);
    return;
  }
  m.close_handles();
  if (m.broken)
    throw std::runtime_error("H5MD: a frame failed to write; the trajectory is kept as " +
                             m.part.string() + " and " + m.path.string() + " is not written");
  publish_file(m.part, m.path);
}

}  // namespace grangas
