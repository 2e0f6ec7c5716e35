// io/run_dir_lock.hpp — an exclusive lock on a run directory, and the cleaning of stale
// temporaries when one is opened.
//
// Every command that writes a run directory (run, resume, analyze, dsmc, sweep points, the
// replicas of an mpirun sweep) holds RunDirLock on it: flock(LOCK_EX) on DIR/.grangas.lock,
// which holds the holder's PID for the message of the one refused. The kernel releases a
// flock when its holder dies, so a lock left by a killed process never blocks (its PID in the
// file is merely stale). Once the lock is held, no grangas process writes into DIR, so every
// `.NAME.tmp-*` file there is a temporary of an atomic write that was killed: removed.
#pragma once
#include <filesystem>

namespace grangas {

inline constexpr const char* kLockFile = ".grangas.lock";

class RunDirLock {
 public:
  // Creates `dir` if needed and takes the lock; InputError (exit 2) naming the holder's PID
  // if another process has it.
  explicit RunDirLock(const std::filesystem::path& dir);
  ~RunDirLock();
  RunDirLock(const RunDirLock&) = delete;
  RunDirLock& operator=(const RunDirLock&) = delete;

 private:
  int fd_ = -1;
};

// Removes the regular files `.NAME.tmp-*` directly in `dir` (the naming of io/atomic_file and
// of the HDF5 writers); returns how many. Call only while holding the directory's lock.
int remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace grangas
