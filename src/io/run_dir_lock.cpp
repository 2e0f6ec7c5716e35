// io/run_dir_lock.cpp — flock() on DIR/.grangas.lock, stale temporaries (see run_dir_lock.hpp).
#include "io/run_dir_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include "core/errors.hpp"

namespace grangas {

namespace fs = std::filesystem;

RunDirLock::RunDirLock(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path file = dir / kLockFile;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0)
    throw std::system_error(errno, std::generic_category(),
                            fmt::format("cannot open the lock file '{}'", file.string()));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char buf[32] = {};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    std::string pid(buf, n > 0 ? size_t(n) : 0);
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw std::system_error(err, std::generic_category(),
                              fmt::format("cannot lock '{}'", file.string()));
    throw InputError(fmt::format(
        "run directory '{}' is in use by grangas process {} (it holds {}); wait for it to end "
        "or stop it",
        dir.string(), pid.empty() ? std::string("?") : pid, kLockFile));
  }
  // Ours now: the PID for the message of a second process (write errors are harmless here).
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, me.data(), me.size(), 0);
  remove_stale_temporaries(dir);
}

RunDirLock::~RunDirLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock; the file stays (unlinking it would race)
}

int remove_stale_temporaries(const fs::path& dir) {
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() < 7 || name[0] != '.' || name.find(".tmp-", 1) == std::string::npos) continue;
    std::error_code e2;
    if (it->is_regular_file(e2) && fs::remove(it->path(), e2)) ++removed;
  }
  return removed;
}

}  // namespace grangas
