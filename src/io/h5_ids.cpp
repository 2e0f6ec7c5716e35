// io/h5_ids.cpp — the raw-id half of io/h5_file.hpp: attributes, extendable datasets and reads
// for the H5MD writer and reader (C API, HDF5 1.10).
#include <fcntl.h>
#include <hdf5.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/h5_file.hpp"

namespace grangas::h5 {

void ensure(int64_t id_or_status, const std::string& what) {
  h5::check(id_or_status, what);  // one line; a full disk named as such
}

PropList::~PropList() {
  if (id >= 0) H5Pclose(id);
}

void attr_ints(int64_t obj, const std::string& name, const std::vector<int32_t>& values) {
  const hsize_t n = values.size();
  Handle space(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr),
               Handle::Kind::Dataspace);
  Handle a(H5Acreate2(obj, name.c_str(), H5T_STD_I32LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
           Handle::Kind::Attribute);
  ensure(a.get(), "create attribute " + name);
  ensure(H5Awrite(a.get(), H5T_NATIVE_INT32, values.data()), "write attribute " + name);
}

void attr_strings(int64_t obj, const std::string& name, const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const auto& s : values) width = std::max(width, s.size() + 1);
  std::vector<char> buf(width * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i)
    std::copy(values[i].begin(), values[i].end(), buf.begin() + i * width);
  Handle type(H5Tcopy(H5T_C_S1), Handle::Kind::Datatype);
  ensure(H5Tset_size(type.get(), width), "set string size of " + name);
  ensure(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "set string padding of " + name);
  const hsize_t n = values.size();
  Handle space(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr),
               Handle::Kind::Dataspace);
  Handle a(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
           Handle::Kind::Attribute);
  ensure(a.get(), "create attribute " + name);
  ensure(H5Awrite(a.get(), type.get(), buf.data()), "write attribute " + name);
}

namespace {

// A 1-d dataset of n values of `file_type`, written from `data` read as `mem_type`: the one
// body of the three typed writers below.
void write_fixed_1d(int64_t loc, const std::string& name, int64_t file_type, int64_t mem_type,
                    std::size_t count, const void* data) {
  const hsize_t n = count;
  Handle space(H5Screate_simple(1, &n, nullptr), Handle::Kind::Dataspace);
  Handle ds(
      H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      Handle::Kind::Dataset);
  ensure(ds.get(), "create dataset " + name);
  ensure(H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
}

}  // namespace

void write_fixed_i64(int64_t loc, const std::string& name, const std::vector<int64_t>& v) {
  write_fixed_1d(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, v.size(), v.data());
}

void write_fixed_f64(int64_t loc, const std::string& name, const std::vector<double>& v) {
  write_fixed_1d(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.size(), v.data());
}

void write_fixed_enum(int64_t loc, const std::string& name, const std::vector<std::string>& names,
                      const std::vector<int32_t>& v) {
  Handle type(H5Tenum_create(H5T_STD_I32LE), Handle::Kind::Datatype);
  ensure(type.get(), "create the enumeration of " + name);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const int32_t value = int32_t(k);
    ensure(H5Tenum_insert(type.get(), names[k].c_str(), &value), "name member " + names[k]);
  }
  // The memory type is the file's (int32 little-endian members): no conversion.
  write_fixed_1d(loc, name, type.get(), type.get(), v.size(), v.data());
}

// An extendable dataset of shape [0 x tail...] with chunks [chunk0 x chunk...].
void create_extendable(int64_t loc, const std::string& name, int64_t type,
                       const std::vector<uint64_t>& tail, uint64_t chunk0,
                       const std::vector<uint64_t>& chunk) {
  std::vector<hsize_t> dims{0}, maxd{H5S_UNLIMITED}, ch{chunk0};
  dims.insert(dims.end(), tail.begin(), tail.end());
  maxd.insert(maxd.end(), tail.begin(), tail.end());
  ch.insert(ch.end(), chunk.begin(), chunk.end());
  Handle space(H5Screate_simple(int(dims.size()), dims.data(), maxd.data()),
               Handle::Kind::Dataspace);
  ensure(space.get(), "create dataspace for " + name);
  PropList plist(H5Pcreate(H5P_DATASET_CREATE));
  ensure(plist.id, "create property list for " + name);
  ensure(H5Pset_chunk(plist.id, int(ch.size()), ch.data()), "set chunks of " + name);
  Handle ds(H5Dcreate2(loc, name.c_str(), type, space.get(), H5P_DEFAULT, plist.id, H5P_DEFAULT),
            Handle::Kind::Dataset);
  ensure(ds.get(), "create dataset " + name);
}

// Grows `ds` by one row along dimension 0 and writes `data` (one row) there.
void append_row(int64_t ds, uint64_t row, int64_t mem_type, const void* data,
                const std::string& what) {
  Handle space0(H5Dget_space(ds), Handle::Kind::Dataspace);
  const int rank = H5Sget_simple_extent_ndims(space0.get());
  ensure(rank, "query rank of " + what);
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space0.get(), dims.data(), nullptr);
  dims[0] = row + 1;
  ensure(H5Dset_extent(ds, dims.data()), "extend " + what);
  Handle fspace(H5Dget_space(ds), Handle::Kind::Dataspace);
  std::vector<hsize_t> start(rank, 0), count(dims);
  start[0] = row, count[0] = 1;
  ensure(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                             nullptr),
         "select row of " + what);
  Handle mspace(H5Screate_simple(rank, count.data(), nullptr), Handle::Kind::Dataspace);
  ensure(H5Dwrite(ds, mem_type, mspace.get(), fspace.get(), H5P_DEFAULT, data), "write " + what);
}

Handle open_bytes(const std::string& bytes, const std::string& name) {
  quiet();
  const PropList fapl(H5Pcreate(H5P_FILE_ACCESS));
  ensure(fapl.id, "create a file access property list");
  ensure(H5Pset_fapl_core(fapl.id, 1 << 20, 0), "select the in-memory driver");
  // HDF5 copies the image: `bytes` may go once the file is open.
  ensure(H5Pset_file_image(fapl.id, const_cast<char*>(bytes.data()), bytes.size()),
         "hand the image of " + name + " to HDF5");
  Handle f(H5Fopen(in_memory_name(name).c_str(), H5F_ACC_RDWR, fapl.id), Handle::Kind::File);
  ensure(f.get(), "open the image of " + name);
  return f;
}

std::string file_bytes(int64_t file, const std::string& name) {
  ensure(H5Fflush(file, H5F_SCOPE_LOCAL), "write " + name);
  const ssize_t n = H5Fget_file_image(file, nullptr, 0);
  ensure(n, "take the image of " + name);
  std::string bytes(static_cast<std::size_t>(n), '\0');
  ensure(H5Fget_file_image(file, bytes.data(), bytes.size()), "take the image of " + name);
  return bytes;
}

void reserve_space(int64_t file, uint64_t bytes, const std::string& path) {
  int* fd = nullptr;  // the POSIX driver's handle is its descriptor
  ensure(H5Fget_vfd_handle(file, H5P_DEFAULT, reinterpret_cast<void**>(&fd)),
         "find the descriptor of " + path);
  struct stat st {};
  if (fd == nullptr || ::fstat(*fd, &st) != 0) return;
  // From 0: HDF5 also writes into holes it left below the end (its metadata blocks).
  int rc;
  do {
    rc = ::fallocate(*fd, FALLOC_FL_KEEP_SIZE, 0, off_t(uint64_t(st.st_size) + bytes));
  } while (rc != 0 && errno == EINTR);
  if (rc == 0) return;
  if (errno == ENOSPC || errno == EDQUOT) throw NoSpaceError(no_space_message(path));
  if (errno == EOPNOTSUPP || errno == ENOSYS || errno == EINVAL) return;  // cannot reserve
  throw std::system_error(errno, std::generic_category(), "cannot reserve space in " + path);
}

int64_t open_objects() {
  return H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL);
}

bool exists(int64_t loc, const std::string& path) {
  std::size_t pos = 0;
  for (;;) {
    const std::size_t slash = path.find('/', pos);
    const std::string prefix = path.substr(0, slash);
    if (H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
    pos = slash + 1;
  }
}

namespace {
Handle open_dataset(int64_t loc, const std::string& name) {
  Handle ds(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), Handle::Kind::Dataset);
  ensure(ds.get(), "open dataset " + name);
  return ds;
}

template <class T>
std::vector<T> read_all(int64_t loc, const std::string& name, int64_t mem_type) {
  Handle ds = open_dataset(loc, name);
  Handle space(H5Dget_space(ds.get()), Handle::Kind::Dataspace);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  ensure(n, "query size of " + name);
  std::vector<T> v(static_cast<std::size_t>(n));
  if (n > 0)
    ensure(H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "read " + name);
  return v;
}
}  // namespace

std::vector<uint64_t> dims(int64_t loc, const std::string& dataset) {
  Handle ds = open_dataset(loc, dataset);
  Handle space(H5Dget_space(ds.get()), Handle::Kind::Dataspace);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  ensure(rank, "query rank of " + dataset);
  std::vector<hsize_t> d(rank);
  H5Sget_simple_extent_dims(space.get(), d.data(), nullptr);
  return {d.begin(), d.end()};
}

std::vector<double> read_f64(int64_t loc, const std::string& dataset) {
  return read_all<double>(loc, dataset, H5T_NATIVE_DOUBLE);
}

std::vector<int64_t> read_i64(int64_t loc, const std::string& dataset) {
  return read_all<int64_t>(loc, dataset, H5T_NATIVE_INT64);
}

std::vector<int64_t> read_labels(int64_t loc, const std::string& dataset,
                                 std::vector<std::pair<int64_t, std::string>>& names) {
  names.clear();
  Handle ds = open_dataset(loc, dataset);
  Handle type(H5Dget_type(ds.get()), Handle::Kind::Datatype);
  ensure(type.get(), "query the type of " + dataset);
  if (H5Tget_class(type.get()) != H5T_ENUM) return read_i64(loc, dataset);
  // HDF5 converts an enumeration only to another enumeration: read the members' values as
  // the native form of the base integer type, then map them through the member list.
  Handle base(H5Tget_super(type.get()), Handle::Kind::Datatype);
  ensure(base.get(), "query the base type of " + dataset);
  if (H5Tget_class(base.get()) != H5T_INTEGER || H5Tget_size(base.get()) > 8)
    throw std::runtime_error("HDF5: the enumeration " + dataset + " is not over an integer type");
  Handle native(H5Tget_native_type(type.get(), H5T_DIR_ASCEND), Handle::Kind::Datatype);
  ensure(native.get(), "make the native type of " + dataset);
  const std::size_t width = H5Tget_size(native.get());
  const bool is_signed = H5Tget_sign(base.get()) == H5T_SGN_2;
  // An integer of `width` bytes in the host's (little-endian: x86-64, arm64) order, widened.
  auto widen = [&](const unsigned char* p) {
    uint64_t u = 0;
    std::memcpy(&u, p, width);
    if (is_signed && width < 8 && ((u >> (8 * width - 1)) & 1)) u |= ~uint64_t(0) << (8 * width);
    return int64_t(u);
  };
  const int members = H5Tget_nmembers(type.get());
  ensure(members, "count the members of " + dataset);
  unsigned char value[8] = {};
  for (int k = 0; k < members; ++k) {
    char* name = H5Tget_member_name(native.get(), unsigned(k));
    ensure(name ? 0 : -1, "read a member name of " + dataset);
    const std::string label(name);
    H5free_memory(name);
    ensure(H5Tget_member_value(native.get(), unsigned(k), value), "value of " + label);
    names.emplace_back(widen(value), label);
  }
  Handle space(H5Dget_space(ds.get()), Handle::Kind::Dataspace);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  ensure(n, "query size of " + dataset);
  std::vector<unsigned char> raw(static_cast<std::size_t>(n) * width);
  if (n > 0)
    ensure(H5Dread(ds.get(), native.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()),
           "read " + dataset);
  std::vector<int64_t> out(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = widen(raw.data() + i * width);
  return out;
}

std::vector<double> read_row_f64(int64_t loc, const std::string& dataset, uint64_t row) {
  Handle ds = open_dataset(loc, dataset);
  Handle fspace(H5Dget_space(ds.get()), Handle::Kind::Dataspace);
  const int rank = H5Sget_simple_extent_ndims(fspace.get());
  if (rank < 1) throw std::runtime_error("HDF5: cannot read a row of the scalar " + dataset);
  std::vector<hsize_t> d(rank), start(rank, 0);
  H5Sget_simple_extent_dims(fspace.get(), d.data(), nullptr);
  if (row >= d[0])
    throw std::runtime_error("HDF5: row " + std::to_string(row) + " of " + dataset +
                             " is beyond its " + std::to_string(d[0]) + " rows");
  start[0] = row, d[0] = 1;
  ensure(
      H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, d.data(), nullptr),
      "select a row of " + dataset);
  Handle mspace(H5Screate_simple(rank, d.data(), nullptr), Handle::Kind::Dataspace);
  std::size_t n = 1;
  for (hsize_t x : d) n *= x;
  std::vector<double> v(n);
  ensure(H5Dread(ds.get(), H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, v.data()),
         "read a row of " + dataset);
  return v;
}

}  // namespace grangas::h5
