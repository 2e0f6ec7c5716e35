// A full disk on a real file system: a run whose directory is on an 80 kB tmpfs ends with
// one line "no space left on DEVICE while writing FILE", exit 1 (no HDF5 error stack, no
// SIGSEGV at exit), its checkpoint intact; copied to a roomy disk, `run --resume` completes
// with the uninterrupted run's summary. Runs with a trajectory on tmpfs of 24 sizes, from too
// small for the first checkpoint to large enough for everything, each end in success or that
// one line, never a signal (which writer meets the full disk depends on the size and the
// wall-clock checkpoints; test_full_disk_writers.cpp meets each one deterministically).
// Also: analyze on a truncated trajectory.h5 is one line, exit 2. The tmpfs needs root (CI
// runs as root); elsewhere the test says why it skips.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>

#include "checkpoint/process_util.hpp"

namespace grangas {
namespace {

using namespace testing_util;

const char* kConfig = R"(
[system]
n_particles = 300
restitution = 0.8
[run]
equilibration = 5
data_sets = 4
data_set_interval = 5
seed = 4
[output]
checkpoint_seconds = 0.01
)";

class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = testing_util::fresh_run_dir("full", kConfig);
    dir_ = cfg_.parent_path();
  }
  void TearDown() override {
    if (mounted_) ::umount2(tiny_.c_str(), MNT_DETACH);
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_, cfg_, tiny_;
  bool mounted_ = false;
};

TEST_F(FullDisk, OneLineExitOneCheckpointIntactResumeCompletes) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a tmpfs (CI runs as root)";
  tiny_ = dir_ / "tiny";
  fs::create_directories(tiny_);
  if (::mount("tmpfs", tiny_.c_str(), "tmpfs", 0, "size=80k") != 0)
    GTEST_SKIP() << "mount(2) of a tmpfs refused: " << std::strerror(errno);
  mounted_ = true;
  const fs::path out = tiny_ / "run";
  EXPECT_EQ(
      run({GRANGAS_EXE, "run", cfg_.string(), "--out", out.string(), "--quiet"}, dir_ / "full.log"),
      1);
  const std::string err = slurp(dir_ / "full.log");
  EXPECT_NE(err.find("no space left on " + tiny_.string() + " while writing"), std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(err.find("HDF5-DIAG"), std::string::npos) << err;
  // An intact checkpoint survives (the newest, or the previous one if the newest failed).
  EXPECT_TRUE(fs::exists(out / "checkpoint.bin") || fs::exists(out / "checkpoint.prev.bin"));

  const fs::path roomy = dir_ / "roomy";
  fs::copy(out, roomy, fs::copy_options::recursive);
  EXPECT_EQ(run({GRANGAS_EXE, "run", "--resume", roomy.string(), "--quiet"}, dir_ / "r.log"), 0)
      << slurp(dir_ / "r.log");
  const fs::path ref = dir_ / "ref";
  EXPECT_EQ(
      run({GRANGAS_EXE, "run", cfg_.string(), "--out", ref.string(), "--quiet"}, dir_ / "ref.log"),
      0);
  EXPECT_EQ(physics(ref / "summary.json").dump(2), physics(roomy / "summary.json").dump(2));

  // analyze on a truncated trajectory.h5: one line, exit 2.
  const fs::path snaps = dir_ / "snaps";
  EXPECT_EQ(run({GRANGAS_EXE, "run", cfg_.string(), "--out", snaps.string(), "--quiet", "--set",
                 "output.snapshots=true"},
                dir_ / "snaps.log"),
            0)
      << slurp(dir_ / "snaps.log");
  const std::string traj = slurp(snaps / "trajectory.h5");
  ASSERT_GT(traj.size(), 4000u);
  std::ofstream(snaps / "trajectory.h5", std::ios::binary | std::ios::trunc)
      << traj.substr(0, traj.size() / 2);
  EXPECT_EQ(
      run({GRANGAS_EXE, "analyze", snaps.string(), "--out", (dir_ / "an").string(), "--quiet"},
          dir_ / "an.log"),
      2);
  const std::string an = slurp(dir_ / "an.log");
  EXPECT_EQ(std::count(an.begin(), an.end(), '\n'), 1) << an;
  EXPECT_NE(an.find("trajectory"), std::string::npos) << an;
}

TEST_F(FullDisk, EveryDiskSizeIsSuccessOrOneLine) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a tmpfs (CI runs as root)";
  tiny_ = dir_ / "tiny";
  fs::create_directories(tiny_);
  int ok = 0, full = 0;
  for (int kb = 60; kb <= 750; kb += 30) {
    SCOPED_TRACE(kb);
    // Root could mount (the skip above): a refusal here, after sizes were checked, is a failure.
    ASSERT_EQ(
        ::mount("tmpfs", tiny_.c_str(), "tmpfs", 0, ("size=" + std::to_string(kb) + "k").c_str()),
        0)
        << "mount(2) of a tmpfs refused: " << std::strerror(errno);
    mounted_ = true;
    const fs::path log = dir_ / ("size" + std::to_string(kb) + ".log");
    const int code = run({GRANGAS_EXE, "run", cfg_.string(), "--out", (tiny_ / "run").string(),
                          "--quiet", "--set", "output.snapshots=true"},
                         log);
    const std::string err = slurp(log);
    ::umount2(tiny_.c_str(), MNT_DETACH);
    mounted_ = false;
    if (code == 0) {
      ++ok;
      continue;
    }
    ++full;
    EXPECT_EQ(code, 1) << err;
    EXPECT_EQ(err.rfind("grangas: error: no space left on " + tiny_.string() + " while writing", 0),
              0u)
        << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  EXPECT_GT(ok, 0);  // the sizes reach both ends
  EXPECT_GT(full, 0);
}

}  // namespace
}  // namespace grangas
