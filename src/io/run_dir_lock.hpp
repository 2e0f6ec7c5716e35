// io/run_dir_lock.hpp — an exclusive lock on a run directory, and the cleaning of stale
// temporaries when one is opened.
//
// Every command that writes a run directory (run, resume, analyze, dsmc, sweep points, a
// sweep's own directory, the replicas of an mpirun sweep) holds RunDirLock on it:
// flock(LOCK_EX) on DIR/.grangas.lock, which holds the holder's PID for the message of the one
// refused. The kernel releases a flock when its holder dies, so a lock left by a killed process
// never blocks (its PID in the file is merely stale). An exclusive holder removes the file
// when it lets go (a finished run leaves none); whoever takes a lock checks that the file it
// locked is still the one at that name, so a removal never lets two processes in at once.
// mpirun ranks that share a run directory hold it shared (Mode::Shared) and each replica's
// directory exclusively, so `grangas run --resume` cannot enter while they work.
//
// Once the lock is held, no grangas process writes into DIR, so every temporary of the tool's
// own naming (io/atomic_file's `.NAME.grangas-tmp-<16 hex digits>`) there is left by a killed
// atomic write: removed. Nothing else is touched.
//
// Nothing is written through a symbolic link: the lock file is opened with O_NOFOLLOW, and a
// directory that holds a symbolic link (or one of its subdirectories does, such as a replica's)
// is refused with one line (InputError, exit 2) before anything is written.
#pragma once
#include <filesystem>

namespace grangas {

inline constexpr const char* kLockFile = ".grangas.lock";

class RunDirLock {
 public:
  enum class Mode { Exclusive, Shared };
  // Creates `dir` if needed and takes the lock; InputError (exit 2) naming the holder's PID
  // if another process has it, or naming a symbolic link found in the directory.
  explicit RunDirLock(const std::filesystem::path& dir, Mode mode = Mode::Exclusive);
  ~RunDirLock();
  RunDirLock(const RunDirLock&) = delete;
  RunDirLock& operator=(const RunDirLock&) = delete;

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  Mode mode_;
};

// Whether `name` (a file name) is a temporary of the tool's own naming.
bool is_own_temporary(const std::string& name);

// Removes the regular files of the tool's temporary naming (is_own_temporary) directly in
// `dir`; returns how many. Call only while holding the directory's lock.
int remove_stale_temporaries(const std::filesystem::path& dir);

// InputError naming the first symbolic link directly in `dir` or in one of its
// subdirectories; nothing if there is none.
void refuse_links(const std::filesystem::path& dir);

}  // namespace grangas
