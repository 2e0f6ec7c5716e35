// io/h5_file.hpp — a thin RAII layer over the HDF5 C API (1.10): a file, groups created on
// demand, double and int64 datasets (1D/2D/scalar), string / double / int attributes and
// dimension scales (libhdf5_hl's H5DS, which h5py, xarray and HDFView read as coordinates), and
// the raw-id helpers of the H5MD writer and reader (h5_ids.cpp). The one HDF5 layer of grangas:
// results.h5, final.h5, trajectory.h5 and sweep.h5 are all written through it. Every
// failure throws std::runtime_error naming the object, so the caller never sees an HDF5 error stack
// half-done; a full disk is core/errors.hpp's NoSpaceError.
//
// HDF5 (1.10) cannot close a file once writing its metadata has failed (its cache is left in a
// state no later flush or close gets out of, and its shutdown at exit then crashes). So HDF5
// never meets a full disk here: whole files are built in memory (the core driver) and written
// by io/atomic_file; the one file HDF5 writes on disk, a trajectory being appended, reserves
// the space of each frame first (reserve_space) and is refused before HDF5 touches it.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace grangas::h5 {

// Turns off HDF5's automatic printing of its error stack (for the calling thread; HDF5 keeps
// one per thread): every failure becomes one of our one-line errors instead. Called by every
// entry point of this layer; cheap after the first call.
void quiet();
// Throws std::runtime_error("HDF5: cannot WHAT") if id_or_status < 0 — or, if HDF5's error
// stack says the disk is full, the line of io/atomic_file's no_space_message for its file.
void check(int64_t id_or_status, const std::string& what);

// Owns one hid_t and closes it with the right H5*close.
class Handle {
 public:
  enum class Kind { File, Group, Dataset, Dataspace, Datatype, Attribute };
  Handle() = default;
  Handle(int64_t id, Kind kind) : id_(id), kind_(kind) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), kind_(o.kind_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  int64_t get() const { return id_; }
  void reset();
  int64_t release() {  // the id, no longer owned (the caller closes it)
    const int64_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  int64_t id_ = -1;
  Kind kind_ = Kind::File;
};

// A file built in memory and written to `path` by close(), all or nothing.
class File {
 public:
  explicit File(const std::string& path);
  // Closes the file and writes it to `path` through io/atomic_file (temporary, fsync,
  // rename): `path` is either the old file or the complete new one. The HDF5 file is closed
  // whatever happens. Further use throws.
  void close();
  // Closes the file and returns its bytes instead of writing them.
  std::string close_to_bytes();

  // "a/b/c": created with all parents if missing; "" or "/" is the root group.
  int64_t group(const std::string& path);

  // Datasets at `group`/`name`. rows x cols row-major for 2D.
  void write_1d(const std::string& group, const std::string& name, const std::vector<double>& v);
  void write_2d(const std::string& group, const std::string& name,
                const std::vector<std::vector<double>>& rows);
  // Integer data (exact integers held as doubles by the samplers) stored as int64.
  void write_1d_int(const std::string& group, const std::string& name,
                    const std::vector<double>& v);
  void write_2d_int(const std::string& group, const std::string& name,
                    const std::vector<std::vector<double>>& rows);
  void write_scalar(const std::string& group, const std::string& name, double v);
  void write_string(const std::string& group, const std::string& name, const std::string& text);
  // A 1D dataset of variable-length UTF-8 strings.
  void write_strings(const std::string& group, const std::string& name,
                     const std::vector<std::string>& v);

  // Attributes on the object at `object` (a group or dataset path, "" = root).
  void attr_string(const std::string& object, const std::string& name, const std::string& v);
  void attr_double(const std::string& object, const std::string& name, double v);
  void attr_int(const std::string& object, const std::string& name, int64_t v);

  // Makes the 1D dataset `scale` a dimension scale named `dim_name`, and ties dimension `dim`
  // of `dataset` to it.
  void make_scale(const std::string& scale, const std::string& dim_name);
  void attach_scale(const std::string& dataset, const std::string& scale, unsigned dim);

 private:
  int64_t open_object(const std::string& object, Handle& holder);
  void write_array(const std::string& group, const std::string& name, int rank,
                   const unsigned long long* dims, const std::vector<double>& flat, bool integer);
  std::string path_;
  Handle file_;
  std::vector<std::pair<std::string, Handle>> groups_;
};

// --- On raw ids (callers include <hdf5.h>): what the H5MD writer and reader need beyond File:
// integer-array and fixed-length string-array attributes (H5MD's `version`, `boundary`), a fixed
// int64 dataset, extendable datasets grown row by row, and whole / row-wise reads.
// Throws std::runtime_error("HDF5: cannot <what>") for a negative id or status.
void ensure(int64_t id_or_status, const std::string& what);

// Owns an HDF5 property list (h5::Handle has no kind for them).
struct PropList {
  explicit PropList(int64_t i) : id(i) {}
  ~PropList();
  PropList(const PropList&) = delete;
  PropList& operator=(const PropList&) = delete;
  int64_t id;
};

// Attribute `name` on object `obj`: int32 array / fixed-length ASCII string array; a single
// value gives a scalar attribute (H5MD's `dimension`, `name`).
void attr_ints(int64_t obj, const std::string& name, const std::vector<int32_t>& values);
void attr_strings(int64_t obj, const std::string& name, const std::vector<std::string>& values);

// A fixed 1D int64 / float64 dataset `name` in group `loc`.
void write_fixed_i64(int64_t loc, const std::string& name, const std::vector<int64_t>& v);
void write_fixed_f64(int64_t loc, const std::string& name, const std::vector<double>& v);
// A fixed 1D HDF5 enumeration dataset (H5MD's `Enumeration`): members names[k] = k over int32,
// values v (each < names.size()). h5py reads it as integers with the names in the dtype.
void write_fixed_enum(int64_t loc, const std::string& name, const std::vector<std::string>& names,
                      const std::vector<int32_t>& v);

// An extendable dataset `name` in `loc` of shape [0 x tail...], chunks [chunk0 x chunk...].
void create_extendable(int64_t loc, const std::string& name, int64_t type,
                       const std::vector<uint64_t>& tail, uint64_t chunk0,
                       const std::vector<uint64_t>& chunk);
// Grows dataset `ds` to row + 1 rows along dimension 0 and writes `data` (one row) at `row`.
void append_row(int64_t ds, uint64_t row, int64_t mem_type, const void* data,
                const std::string& what);

// The name HDF5 knows an in-memory file for `path` by: unique, so that it never clashes with a
// file of that path open on disk in this process (being read, or by h5py).
std::string in_memory_name(const std::string& path);

// Opens the bytes of a whole HDF5 file (from File::close_to_bytes) in memory for writing: what
// is written goes nowhere until file_bytes() takes it.
Handle open_bytes(const std::string& bytes, const std::string& name);
// The current bytes of a file opened by open_bytes (flushed first).
std::string file_bytes(int64_t file, const std::string& name);

// Makes sure `bytes` more than the file's present size are allocated on its disk for file
// `file` (opened on disk for writing), so that HDF5's next writes cannot meet a full disk.
// Throws NoSpaceError naming `path` if the disk cannot hold them; a file system that cannot
// reserve (no fallocate) is let through.
void reserve_space(int64_t file, uint64_t bytes, const std::string& path);

// The HDF5 objects (files, groups, datasets, ...) open in this process: 0 between writes.
int64_t open_objects();

// Reading (loc: a file or group id; names relative to it).
bool exists(int64_t loc, const std::string& path);  // every component of `path` exists
std::vector<uint64_t> dims(int64_t loc, const std::string& dataset);
std::vector<double> read_f64(int64_t loc, const std::string& dataset);  // whole dataset
std::vector<int64_t> read_i64(int64_t loc, const std::string& dataset);
// An integer or enumeration dataset as integers; `names` gets an enumeration's (value, name)
// members (empty for a plain integer dataset).
std::vector<int64_t> read_labels(int64_t loc, const std::string& dataset,
                                 std::vector<std::pair<int64_t, std::string>>& names);
// Row `row` (index along dimension 0) of a dataset of rank >= 1, as doubles.
std::vector<double> read_row_f64(int64_t loc, const std::string& dataset, uint64_t row);

}  // namespace grangas::h5
