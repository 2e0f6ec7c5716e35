// io/atomic_file.cpp — temp file + fsync + rename + directory fsync (POSIX).
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <random>
#include <string>
#include <system_error>

#include "core/errors.hpp"

namespace grangas {

namespace {

constexpr std::string_view kTempMarker = ".grangas-tmp-";

bool hex16(std::string_view s) {
  return s.size() == 16 && s.find_first_not_of("0123456789abcdef") == std::string_view::npos;
}

[[noreturn]] void fail(int err, const std::filesystem::path& path, std::string_view step) {
  if (err == ENOSPC || err == EDQUOT) throw NoSpaceError(no_space_message(path));
  throw std::system_error(err, std::generic_category(),
                          fmt::format("cannot write '{}' ({})", path.string(), step));
}

// Closes the temporary file and removes it unless the rename has happened.
class TempFile final : public AtomicFileOut {
 public:
  TempFile(const std::filesystem::path& target) : target_(target) {
    const std::filesystem::path dir = target.parent_path().empty() ? "." : target.parent_path();
    std::random_device rd;
    // O_EXCL with a random name: no collision with concurrent writers, and open()
    // applies the umask itself (mkstemp would force 0600).
    for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
      const uint64_t tag = (static_cast<uint64_t>(rd()) << 32) ^ rd();
      path_ = dir / fmt::format(".{}{}{:016x}", target.filename().string(), kTempMarker, tag);
      fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd_ < 0 && errno != EEXIST) fail(errno, target_, "create temporary file");
    }
    if (fd_ < 0) fail(EEXIST, target_, "create temporary file");
  }
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!renamed_) ::unlink(path_.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  void write(std::string_view bytes) override {
    while (!bytes.empty()) {
      const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) fail(errno, target_, "write");
      bytes.remove_prefix(static_cast<size_t>(n));
    }
  }
  void write_at(uint64_t offset, std::string_view bytes) override {
    while (!bytes.empty()) {
      const ssize_t n = ::pwrite(fd_, bytes.data(), bytes.size(), off_t(offset));
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) fail(errno, target_, "write");
      bytes.remove_prefix(static_cast<size_t>(n));
      offset += uint64_t(n);
    }
  }
  void sync_and_close() {
    if (::fsync(fd_) != 0) fail(errno, target_, "fsync");
    const int fd = fd_;
    fd_ = -1;
    // close() can report a delayed write error (e.g. on NFS); the data is then not safe.
    if (::close(fd) != 0) fail(errno, target_, "close");
  }
  const std::filesystem::path& path() const { return path_; }
  void rename_over_target() {
    if (::rename(path_.c_str(), target_.c_str()) != 0) fail(errno, target_, "rename");
    renamed_ = true;
  }

 private:
  std::filesystem::path target_;
  std::filesystem::path path_;
  int fd_ = -1;
  bool renamed_ = false;
};

void sync_directory(const std::filesystem::path& target) {
  const std::filesystem::path dir = target.parent_path().empty() ? "." : target.parent_path();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(errno, target, "open directory for fsync (file already replaced)");
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) fail(err, target, "fsync directory (file already replaced)");
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view bytes) {
  write_file_atomic_stream(path, [&](AtomicFileOut& out) { out.write(bytes); });
}

void write_file_atomic_stream(const std::filesystem::path& path,
                              const std::function<void(AtomicFileOut&)>& write) {
  if (path.filename().empty()) fail(EISDIR, path, "path names no file");
  TempFile tmp(path);
  write(tmp);
  tmp.sync_and_close();
  tmp.rename_over_target();
  sync_directory(path);
}

void publish_file(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  fsync_path(tmp, false);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail(errno, path, "rename");
  sync_directory(path);
}

void fsync_path(const std::filesystem::path& p, bool directory) {
  const int fd = ::open(p.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) throw std::system_error(errno, std::generic_category(), "open " + p.string());
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // fsync reports a write-back that met a full disk (ENOSPC, EDQUOT) too: the same
  // NoSpaceError as a write, so a sweep keeps the point pending instead of failed.
  if (rc != 0) fail(err, p, "fsync");
}

bool is_atomic_temporary(std::string_view name) {
  if (name.size() < 2 || name[0] != '.') return false;
  // Ours: .NAME.grangas-tmp-<16 hex>; and .NAME.tmp-<16 hex>, the naming of earlier versions.
  for (std::string_view marker : {kTempMarker, std::string_view(".tmp-")}) {
    const std::size_t at = name.rfind(marker);
    if (at != std::string_view::npos && at > 1 && hex16(name.substr(at + marker.size())))
      return true;
  }
  return false;
}

bool is_no_space_message(std::string_view line) {
  return line.starts_with("no space left on ");
}

std::string no_space_message(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path dir = fs::absolute(file, ec).parent_path();
  // The mount point: the highest ancestor on the same device.
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) {
    const dev_t dev = st.st_dev;
    while (dir.has_parent_path() && dir.parent_path() != dir) {
      struct stat up {};
      if (::stat(dir.parent_path().c_str(), &up) != 0 || up.st_dev != dev) break;
      dir = dir.parent_path();
    }
  }
  return fmt::format("no space left on {} while writing {}", dir.string(), file.string());
}

}  // namespace grangas
