// io/atomic_file.hpp — replace a file's contents atomically (all or nothing).
//
// Readers see either the old file or the complete new one, never a torn write,
// and a crash or full disk leaves the old file as it was.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace grangas {

// Writes `bytes` to a temporary file in the directory of `path` (`.NAME.grangas-tmp-<16 hex
// digits>`, created with O_EXCL: never an existing file or a link), fsyncs it, renames
// it over `path` and fsyncs the directory. The new file gets the usual
// 0666 & ~umask permissions. On failure before the rename the temporary file is
// removed, `path` is untouched, and std::system_error names `path` and the step
// that failed. The directory must exist.
// A full disk (ENOSPC, EDQUOT) is NoSpaceError(no_space_message(path)) instead.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// The open temporary file of write_file_atomic_stream.
class AtomicFileOut {
 public:
  virtual void write(std::string_view bytes) = 0;                      // appends
  virtual void write_at(uint64_t offset, std::string_view bytes) = 0;  // overwrites written bytes
 protected:
  ~AtomicFileOut() = default;
};

// The same, for contents produced piece by piece (a checkpoint streamed from the engine,
// never held whole in memory): `write(out)` appends to the temporary file and may patch what
// it wrote before (a header that depends on what follows). Then as write_file_atomic; if
// `write` throws, the temporary is removed, `path` is untouched and the exception propagates.
// write_file_atomic is this with one piece.
void write_file_atomic_stream(const std::filesystem::path& path,
                              const std::function<void(AtomicFileOut& out)>& write);

// For files written in place over a long time under a temporary name (trajectory .part files):
// fsyncs `tmp`, renames it over `path` and fsyncs the directory. Throws std::system_error.
void publish_file(const std::filesystem::path& tmp, const std::filesystem::path& path);

// "no space left on DEVICE while writing FILE", DEVICE the mount point holding `file`: the one
// line a full disk ends a command with (exit 1; checkpoints are only ever replaced atomically).
std::string no_space_message(const std::filesystem::path& file);
// Whether `name` is a temporary file name of write_file_atomic (of this or an earlier version).
bool is_atomic_temporary(std::string_view name);

// Whether `line` is such a line (what an MPI rank or a sweep point reports as text).
bool is_no_space_message(std::string_view line);

// fsync a file (directory = false) or a directory, for writers that build a file under a
// temporary name themselves (HDF5) and rename it; throws std::system_error naming `p`.
void fsync_path(const std::filesystem::path& p, bool directory);

}  // namespace grangas
