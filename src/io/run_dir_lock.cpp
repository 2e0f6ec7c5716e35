// io/run_dir_lock.cpp — flock() on DIR/.grangas.lock, stale temporaries, links (see
// run_dir_lock.hpp).
#include "io/run_dir_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

namespace grangas {

namespace fs = std::filesystem;

namespace {

std::string holder_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid(buf, n > 0 ? size_t(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? std::string("?") : pid;
}

// Whether `fd` is still the file at `path` (not removed by a holder that let go meanwhile).
bool still_there(int fd, const fs::path& path) {
  struct stat a {
  }, b{};
  return ::fstat(fd, &a) == 0 && ::lstat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

}  // namespace

RunDirLock::RunDirLock(const fs::path& dir, Mode mode) : file_(dir / kLockFile), mode_(mode) {
  fs::create_directories(dir);
  refuse_links(dir);
  for (int attempt = 0;; ++attempt) {
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno == ELOOP)
      throw InputError(
          fmt::format("run directory '{}' holds a symbolic link {}; refusing to "
                      "write through it (remove the link)",
                      dir.string(), kLockFile));
    if (fd_ < 0)
      throw std::system_error(errno, std::generic_category(),
                              fmt::format("cannot open the lock file '{}'", file_.string()));
    if (::flock(fd_, (mode == Mode::Shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
      const int err = errno;
      const std::string pid = holder_pid(fd_);
      ::close(fd_);
      fd_ = -1;
      if (err != EWOULDBLOCK)
        throw std::system_error(err, std::generic_category(),
                                fmt::format("cannot lock '{}'", file_.string()));
      throw InputError(fmt::format(
          "run directory '{}' is in use by grangas process {} (it holds {}); wait for it to "
          "end or stop it",
          dir.string(), pid, kLockFile));
    }
    if (still_there(fd_, file_)) break;
    ::close(fd_);  // its holder removed it as we took it: take the new one
    fd_ = -1;
    if (attempt == 100)
      throw std::runtime_error(fmt::format("cannot lock '{}': it keeps changing", file_.string()));
  }
  if (mode == Mode::Exclusive) {
    // Ours now: the PID for the message of a second process (write errors are harmless here).
    const std::string me = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, me.data(), me.size(), 0);
    remove_stale_temporaries(dir);
  }
}

RunDirLock::~RunDirLock() {
  if (fd_ < 0) return;
  // Removed while still held, then released: a process that opened it meanwhile finds the
  // name gone or new when it gets the lock (still_there) and tries again.
  if (mode_ == Mode::Exclusive) ::unlink(file_.c_str());
  ::close(fd_);
}

bool is_own_temporary(const std::string& name) {
  return is_atomic_temporary(name);
}

int remove_stale_temporaries(const fs::path& dir) {
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!is_own_temporary(it->path().filename().string())) continue;
    std::error_code e2;
    if (it->symlink_status(e2).type() == fs::file_type::regular && fs::remove(it->path(), e2))
      ++removed;
  }
  return removed;
}

void refuse_links(const fs::path& dir) {
  auto scan = [](const fs::path& d, auto& self, int depth) -> void {
    std::error_code ec;
    for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code e2;
      const fs::file_type t = it->symlink_status(e2).type();
      if (t == fs::file_type::symlink)
        throw InputError(fmt::format(
            "'{}' is a symbolic link; grangas writes no file through a link in a run directory "
            "(remove it)",
            it->path().string()));
      if (t == fs::file_type::directory && depth > 0) self(it->path(), self, depth - 1);
    }
  };
  scan(dir, scan, 1);
}

}  // namespace grangas
