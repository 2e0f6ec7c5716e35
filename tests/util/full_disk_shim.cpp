// tests/util/full_disk_shim.cpp — a full disk without root, for the full-disk tests: a library
// loaded with LD_PRELOAD (libgrangas_full_disk.so) that puts the files whose path contains
// PATTERN on a disk with FREE bytes free, from GRANGAS_TEST_FULL_DISK="PATTERN:FREE".
//
// It sits at the C library's entry points that HDF5's POSIX driver, libstdc++'s streams and
// io/atomic_file call (write, pwrite, writev, fallocate), and fails a call that would allocate
// more than is left with errno ENOSPC, as the kernel does: the callers take their real error
// paths. Bytes count once they lie past the end of what the file already had (its size when
// first written, or what fallocate reserved), so a write inside a reservation always succeeds,
// as on a real disk. Removing a file frees nothing: every file on this disk adds up.
// "PATTERN:fsync" is a disk whose space runs out at write-back (delayed allocation, NFS, thin
// provisioning): writes succeed and fsync / fdatasync of those files fail with ENOSPC.
// A tmpfs of a given size (tests/checkpoint/test_full_disk.cpp, as root) checks the kernel's own.
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

constexpr int kMaxFd = 4096;
std::atomic<long long> g_used{0};
std::atomic<long long> g_end[kMaxFd];  // allocated end of each matching descriptor (0 = unknown)

// The configuration: pattern and free bytes (free < 0: the shim is off). A test that links the
// shim into its own executable changes the variable between cases: a new value is a new disk.
struct Disk {
  char env[600] = {};
  char pattern[512] = {};
  long long free = -1;
  bool fsync_fails = false;
};

const Disk& disk() {
  static Disk d;
  const char* env = std::getenv("GRANGAS_TEST_FULL_DISK");
  if (env == nullptr) env = "";
  if (std::strncmp(env, d.env, sizeof d.env) == 0) return d;
  d = Disk{};
  std::strncpy(d.env, env, sizeof d.env - 1);
  g_used = 0;
  for (auto& e : g_end) e.store(0);
  const char* colon = std::strrchr(env, ':');
  if (!colon || size_t(colon - env) >= sizeof d.pattern) return d;
  std::memcpy(d.pattern, env, size_t(colon - env));
  d.fsync_fails = std::strcmp(colon + 1, "fsync") == 0;
  d.free = d.fsync_fails ? (1LL << 62) : std::atoll(colon + 1);
  return d;
}

bool on_disk(int fd) {
  const Disk& d = disk();
  if (d.free < 0 || fd < 0 || fd >= kMaxFd) return false;
  char link[64], target[4096];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = ::readlink(link, target, sizeof target - 1);
  if (n <= 0) return false;
  target[n] = '\0';
  return std::strstr(target, d.pattern) != nullptr;
}

// Takes the space for bytes [offset, end) of `fd`; false (errno ENOSPC) if it does not fit.
bool take(int fd, long long end) {
  if (!on_disk(fd)) return true;
  long long have = g_end[fd].load();
  if (have == 0) {
    struct stat st {};
    have = ::fstat(fd, &st) == 0 ? (long long)st.st_size : 0;
  }
  const long long grow = end > have ? end - have : 0;
  if (g_used.load() + grow > disk().free) {
    errno = ENOSPC;
    return false;
  }
  g_used += grow;
  if (end > have) have = end;
  g_end[fd].store(have);
  return true;
}

long long position(int fd) {
  const off_t at = ::lseek(fd, 0, SEEK_CUR);
  return at < 0 ? 0 : (long long)at;
}

template <class F>
F real(const char* name) {
  return reinterpret_cast<F>(::dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

ssize_t write(int fd, const void* buf, size_t n) {
  static auto next = real<ssize_t (*)(int, const void*, size_t)>("write");
  if (!take(fd, position(fd) + (long long)n)) return -1;
  return next(fd, buf, n);
}

ssize_t pwrite(int fd, const void* buf, size_t n, off_t offset) {
  static auto next = real<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
  if (!take(fd, (long long)offset + (long long)n)) return -1;
  return next(fd, buf, n, offset);
}

ssize_t pwrite64(int fd, const void* buf, size_t n, off_t offset) {
  static auto next = real<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite64");
  if (!take(fd, (long long)offset + (long long)n)) return -1;
  return next(fd, buf, n, offset);
}

ssize_t writev(int fd, const struct iovec* iov, int count) {
  static auto next = real<ssize_t (*)(int, const struct iovec*, int)>("writev");
  long long n = 0;
  for (int i = 0; i < count; ++i) n += (long long)iov[i].iov_len;
  if (!take(fd, position(fd) + n)) return -1;
  return next(fd, iov, count);
}

int fallocate(int fd, int mode, off_t offset, off_t len) {
  static auto next = real<int (*)(int, int, off_t, off_t)>("fallocate");
  if (!(mode & FALLOC_FL_PUNCH_HOLE) && !take(fd, (long long)offset + (long long)len)) return -1;
  return next(fd, mode, offset, len);
}

int fallocate64(int fd, int mode, off_t offset, off_t len) {
  static auto next = real<int (*)(int, int, off_t, off_t)>("fallocate64");
  if (!(mode & FALLOC_FL_PUNCH_HOLE) && !take(fd, (long long)offset + (long long)len)) return -1;
  return next(fd, mode, offset, len);
}

// fsync and fdatasync: the write-back of a "PATTERN:fsync" disk's files fails.
static int synced(int fd, int (*next)(int)) {
  if (disk().fsync_fails && on_disk(fd)) {
    errno = ENOSPC;
    return -1;
  }
  return next(fd);
}

int fsync(int fd) {
  static auto next = real<int (*)(int)>("fsync");
  return synced(fd, next);
}

int fdatasync(int fd) {
  static auto next = real<int (*)(int)>("fdatasync");
  return synced(fd, next);
}

int close(int fd) {
  static auto next = real<int (*)(int)>("close");
  if (fd >= 0 && fd < kMaxFd) g_end[fd].store(0);
  return next(fd);
}

}  // extern "C"
