// Tests of write_file_atomic: content, replacement, permissions, and no damage on failure.
#include "io/atomic_file.hpp"

#include <grp.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace grangas {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("grangas_atomic_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(dir_);
  }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  size_t entries() const {
    return static_cast<size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesANewFileAndLeavesNoTemporary) {
  write_file_atomic(dir_ / "a.json", "{\"x\": 1}\n");
  EXPECT_EQ(slurp(dir_ / "a.json"), "{\"x\": 1}\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, ReplacesAnExistingFile) {
  write_file_atomic(dir_ / "a.txt", "old");
  write_file_atomic(dir_ / "a.txt", std::string(1 << 20, 'z'));
  EXPECT_EQ(slurp(dir_ / "a.txt"), std::string(1 << 20, 'z'));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, WritesEmptyAndBinaryContent) {
  write_file_atomic(dir_ / "empty", "");
  EXPECT_EQ(fs::file_size(dir_ / "empty"), 0u);
  const std::string bin("a\0b\xff", 4);
  write_file_atomic(dir_ / "bin", bin);
  EXPECT_EQ(slurp(dir_ / "bin"), bin);
}

TEST_F(AtomicFile, PermissionsFollowTheUmask) {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  write_file_atomic(dir_ / "p", "x");
  struct stat st {};
  ASSERT_EQ(::stat((dir_ / "p").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

TEST_F(AtomicFile, MissingDirectoryThrowsNamingThePath) {
  const fs::path target = dir_ / "no" / "such" / "file.txt";
  try {
    write_file_atomic(target, "x");
    FAIL() << "no exception";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFile, TargetThatIsADirectoryIsLeftAlone) {
  fs::create_directory(dir_ / "sub");
  write_file_atomic(dir_ / "sub" / "keep", "precious");
  EXPECT_THROW(write_file_atomic(dir_ / "sub", "x"), std::system_error);
  EXPECT_TRUE(fs::is_directory(dir_ / "sub"));
  EXPECT_EQ(slurp(dir_ / "sub" / "keep"), "precious");
  EXPECT_EQ(entries(), 1u);  // no temporary left behind
}

// Directory permissions bind only an unprivileged process, and CI runs as root: there the
// attempt runs in a child that has dropped to nobody (uid and gid 65534), so the test runs
// everywhere instead of skipping.
TEST_F(AtomicFile, ReadOnlyDirectoryKeepsTheOldFile) {
  write_file_atomic(dir_ / "r.txt", "old");
  fs::permissions(dir_, fs::perms::owner_write, fs::perm_options::remove);
  if (::geteuid() == 0) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      int code = 3;  // could not drop to nobody
      if (::setgroups(0, nullptr) == 0 && ::setgid(65534) == 0 && ::setuid(65534) == 0) {
        try {
          write_file_atomic(dir_ / "r.txt", "new");
          code = 1;  // written
        } catch (const std::system_error&) {
          code = 0;  // refused, as it must be
        } catch (...) {
          code = 2;  // refused with the wrong error
        }
      }
      ::_exit(code);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0)
        << "0: refused with std::system_error, 1: written, 2: another error, 3: no setuid";
  } else {
    EXPECT_THROW(write_file_atomic(dir_ / "r.txt", "new"), std::system_error);
  }
  fs::permissions(dir_, fs::perms::owner_write, fs::perm_options::add);
  EXPECT_EQ(slurp(dir_ / "r.txt"), "old");
  EXPECT_EQ(entries(), 1u);
}

// A file-size limit makes write() fail with EFBIG even for root: a stand-in for a full disk.
TEST_F(AtomicFile, FailedWriteKeepsTheOldFile) {
  write_file_atomic(dir_ / "big.txt", "old");
  rlimit old_limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  rlimit small = old_limit;
  small.rlim_cur = 4096;
  auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  std::string what;
  try {
    write_file_atomic(dir_ / "big.txt", std::string(100000, 'x'));
  } catch (const std::system_error& e) {
    threw = true;
    what = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_NE(what.find("big.txt"), std::string::npos) << what;
  EXPECT_EQ(slurp(dir_ / "big.txt"), "old");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, RelativePathUsesTheCurrentDirectory) {
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  write_file_atomic("rel.txt", "here");
  fs::current_path(cwd);
  EXPECT_EQ(slurp(dir_ / "rel.txt"), "here");
}

}  // namespace
}  // namespace grangas
