// io/h5_file.cpp — RAII HDF5 helpers (C API).
#include "io/h5_file.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <sys/stat.h>

#include <atomic>
#include <cerrno>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

namespace grangas::h5 {

void quiet() {
  thread_local const bool done = (H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr), true);
  (void)done;
}

namespace {

// What HDF5's error stack says: a full disk (errno 28 in the POSIX driver's message) and the
// file it names.
struct StackInfo {
  bool no_space = false;
  std::string file;
};

herr_t read_entry(unsigned, const H5E_error2_t* e, void* data) {
  auto& info = *static_cast<StackInfo*>(data);
  const std::string d = e->desc ? e->desc : "";
  if (d.find("errno = 28") != std::string::npos || d.find("No space left") != std::string::npos) {
    info.no_space = true;
    const std::size_t at = d.find("filename = '");
    if (at != std::string::npos && info.file.empty())
      info.file = d.substr(at + 12, d.find('\'', at + 12) - (at + 12));
  }
  return 0;
}

}  // namespace

namespace {
// The one-line message for a failed call, from HDF5's error stack (which it then clears).
std::string failure_message(const std::string& what) {
  StackInfo info;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, read_entry, &info);
  H5Eclear2(H5E_DEFAULT);
  if (info.no_space) return no_space_message(info.file.empty() ? what : info.file);
  return "HDF5: cannot " + what;
}
}  // namespace

void check(int64_t id_or_status, const std::string& what) {
  if (id_or_status >= 0) return;
  const std::string line = failure_message(what);
  if (line.rfind("no space left", 0) == 0) throw NoSpaceError(line);
  throw std::runtime_error(line);
}

namespace {

std::string join(const std::string& group, const std::string& name) {
  if (group.empty() || group == "/") return name;
  return group + "/" + name;
}

// A variable-length UTF-8 string type.
Handle string_type() {
  Handle t(H5Tcopy(H5T_C_S1), Handle::Kind::Datatype);
  check(t.get(), "copy string type");
  check(H5Tset_size(t.get(), H5T_VARIABLE), "set string size");
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "set string charset");
  return t;
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_, kind_ = o.kind_;
    o.id_ = -1;
  }
  return *this;
}

void Handle::reset() {
  if (id_ < 0) return;
  switch (kind_) {
    case Kind::File:
      H5Fclose(id_);
      break;
    case Kind::Group:
      H5Gclose(id_);
      break;
    case Kind::Dataset:
      H5Dclose(id_);
      break;
    case Kind::Dataspace:
      H5Sclose(id_);
      break;
    case Kind::Datatype:
      H5Tclose(id_);
      break;
    case Kind::Attribute:
      H5Aclose(id_);
      break;
  }
  id_ = -1;
}

namespace {
// A file access property list of the core driver without backing store: the file lives in
// memory (grown 1 MiB at a time) and HDF5 writes nothing to disk.
int64_t in_memory_access() {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  check(fapl, "create a file access property list");
  if (H5Pset_fapl_core(fapl, 1 << 20, 0) < 0) {
    H5Pclose(fapl);
    check(-1, "select the in-memory driver");
  }
  return fapl;
}
}  // namespace

std::string in_memory_name(const std::string& path) {
  static std::atomic<uint64_t> count{0};
  return path + " (in memory " + std::to_string(++count) + ")";
}

File::File(const std::string& path) : path_(path) {
  quiet();
  const PropList fapl(in_memory_access());
  file_ = Handle(H5Fcreate(in_memory_name(path).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id),
                 Handle::Kind::File);
  check(file_.get(), "create " + path);
}

std::string File::close_to_bytes() {
  groups_.clear();
  if (file_.get() < 0) throw std::runtime_error("HDF5: file " + path_ + " is closed");
  Handle file = std::move(file_);  // closed on the way out, whatever happens
  return file_bytes(file.get(), path_);
}

void File::close() {
  if (file_.get() < 0) return;
  write_file_atomic(path_, close_to_bytes());
}

int64_t File::group(const std::string& path) {
  if (file_.get() < 0) throw std::runtime_error("HDF5: file " + path_ + " is closed");
  if (path.empty() || path == "/") return file_.get();
  for (const auto& [name, h] : groups_)
    if (name == path) return h.get();
  const std::size_t slash = path.rfind('/');
  const int64_t parent = slash == std::string::npos ? file_.get() : group(path.substr(0, slash));
  const std::string leaf = slash == std::string::npos ? path : path.substr(slash + 1);
  Handle g(H5Gcreate2(parent, leaf.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
           Handle::Kind::Group);
  check(g.get(), "create group " + path);
  groups_.emplace_back(path, std::move(g));
  return groups_.back().second.get();
}

namespace {

std::vector<double> flatten(const std::vector<std::vector<double>>& rows, const std::string& what) {
  const std::size_t c = rows.empty() ? 0 : rows[0].size();
  std::vector<double> flat;
  flat.reserve(rows.size() * c);
  for (const auto& row : rows) {
    if (row.size() != c) throw std::runtime_error("HDF5: ragged rows for " + what);
    flat.insert(flat.end(), row.begin(), row.end());
  }
  return flat;
}

}  // namespace

void File::write_array(const std::string& grp, const std::string& name, int rank,
                       const unsigned long long* dims, const std::vector<double>& flat,
                       bool integer) {
  const std::string what = join(grp, name);
  hsize_t d[2] = {0, 0};
  for (int i = 0; i < rank; ++i) d[i] = dims[i];
  Handle space(H5Screate_simple(rank, d, nullptr), Handle::Kind::Dataspace);
  check(space.get(), "create dataspace for " + what);
  Handle ds(H5Dcreate2(group(grp), name.c_str(), integer ? H5T_STD_I64LE : H5T_IEEE_F64LE,
                       space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            Handle::Kind::Dataset);
  check(ds.get(), "create dataset " + what);
  if (flat.empty()) return;
  if (!integer) {
    check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, flat.data()),
          "write " + what);
    return;
  }
  std::vector<int64_t> ints(flat.size());
  for (std::size_t i = 0; i < flat.size(); ++i) {
    ints[i] = static_cast<int64_t>(flat[i]);
    if (static_cast<double>(ints[i]) != flat[i]) {
      throw std::runtime_error("HDF5: " + what + " holds a value that is not an integer");
    }
  }
  check(H5Dwrite(ds.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, ints.data()),
        "write " + what);
}

void File::write_2d(const std::string& grp, const std::string& name,
                    const std::vector<std::vector<double>>& rows) {
  const unsigned long long dims[2] = {rows.size(), rows.empty() ? 0 : rows[0].size()};
  write_array(grp, name, 2, dims, flatten(rows, join(grp, name)), false);
}

void File::write_2d_int(const std::string& grp, const std::string& name,
                        const std::vector<std::vector<double>>& rows) {
  const unsigned long long dims[2] = {rows.size(), rows.empty() ? 0 : rows[0].size()};
  write_array(grp, name, 2, dims, flatten(rows, join(grp, name)), true);
}

void File::write_1d(const std::string& grp, const std::string& name, const std::vector<double>& v) {
  const unsigned long long dims[1] = {v.size()};
  write_array(grp, name, 1, dims, v, false);
}

void File::write_1d_int(const std::string& grp, const std::string& name,
                        const std::vector<double>& v) {
  const unsigned long long dims[1] = {v.size()};
  write_array(grp, name, 1, dims, v, true);
}

void File::write_scalar(const std::string& grp, const std::string& name, double v) {
  Handle space(H5Screate(H5S_SCALAR), Handle::Kind::Dataspace);
  Handle ds(H5Dcreate2(group(grp), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                       H5P_DEFAULT, H5P_DEFAULT),
            Handle::Kind::Dataset);
  check(ds.get(), "create dataset " + join(grp, name));
  check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v),
        "write " + join(grp, name));
}

void File::write_string(const std::string& grp, const std::string& name, const std::string& text) {
  Handle type = string_type();
  Handle space(H5Screate(H5S_SCALAR), Handle::Kind::Dataspace);
  Handle ds(H5Dcreate2(group(grp), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                       H5P_DEFAULT),
            Handle::Kind::Dataset);
  check(ds.get(), "create dataset " + join(grp, name));
  const char* p = text.c_str();
  check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p),
        "write " + join(grp, name));
}

void File::write_strings(const std::string& grp, const std::string& name,
                         const std::vector<std::string>& v) {
  std::vector<const char*> p;
  for (const std::string& s : v) p.push_back(s.c_str());
  Handle type = string_type();
  const hsize_t n = v.size();
  Handle space(H5Screate_simple(1, &n, nullptr), Handle::Kind::Dataspace);
  check(space.get(), "create dataspace for " + join(grp, name));
  Handle ds(H5Dcreate2(group(grp), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                       H5P_DEFAULT),
            Handle::Kind::Dataset);
  check(ds.get(), "create dataset " + join(grp, name));
  if (!p.empty())
    check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()),
          "write " + join(grp, name));
}

int64_t File::open_object(const std::string& object, Handle& holder) {
  if (object.empty() || object == "/") return group("");
  for (const auto& [name, h] : groups_)
    if (name == object) return h.get();
  const int64_t id = H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT);
  check(id, "open " + object);
  // Close it later with the H5*close of its own kind.
  holder = Handle(id, H5Iget_type(id) == H5I_DATASET ? Handle::Kind::Dataset : Handle::Kind::Group);
  return holder.get();
}

namespace {
void write_attr(int64_t obj, const std::string& name, int64_t type, const void* data,
                const std::string& where) {
  Handle space(H5Screate(H5S_SCALAR), Handle::Kind::Dataspace);
  Handle a(H5Acreate2(obj, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
           Handle::Kind::Attribute);
  check(a.get(), "create attribute " + name + " on " + where);
  check(H5Awrite(a.get(), type, data), "write attribute " + name + " on " + where);
}
}  // namespace

void File::attr_string(const std::string& object, const std::string& name, const std::string& v) {
  Handle holder;
  Handle type = string_type();
  const char* p = v.c_str();
  write_attr(open_object(object, holder), name, type.get(), &p, object);
}

void File::attr_double(const std::string& object, const std::string& name, double v) {
  Handle holder;
  write_attr(open_object(object, holder), name, H5T_NATIVE_DOUBLE, &v, object);
}

void File::attr_int(const std::string& object, const std::string& name, int64_t v) {
  Handle holder;
  write_attr(open_object(object, holder), name, H5T_NATIVE_INT64, &v, object);
}

void File::make_scale(const std::string& scale, const std::string& dim_name) {
  Handle holder;
  check(H5DSset_scale(open_object(scale, holder), dim_name.c_str()),
        "make " + scale + " a dimension scale");
}

void File::attach_scale(const std::string& dataset, const std::string& scale, unsigned dim) {
  Handle d, sc;
  const int64_t did = open_object(dataset, d);
  check(H5DSattach_scale(did, open_object(scale, sc), dim),
        "attach scale " + scale + " to " + dataset);
}

}  // namespace grangas::h5
