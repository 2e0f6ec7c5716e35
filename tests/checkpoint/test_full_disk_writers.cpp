// A full disk at each writer, without root: tests/util/full_disk_shim.cpp (LD_PRELOAD into the
// grangas processes, linked into this test for the in-process cases) gives the files whose path
// contains a pattern a disk of a given free size, failing the write, pwrite, writev or
// fallocate that would overflow it with ENOSPC, as the kernel does.
//
// For each writer (results.h5, final.h5, trajectory.h5 from its first byte and after some
// frames, the checkpoint, summary.json, the sweep table): the command ends with the one line
// "no space left on DEVICE while writing FILE" naming that file, exit 1 (never a signal: HDF5
// cannot close a file whose metadata write failed, and its shutdown at exit crashed on it), the
// checkpoints intact; with room, `run --resume` completes with the uninterrupted run's summary
// bit for bit. A sweep point that meets a full disk writes no summary.json and is continued by
// the next sweep. In-process, each HDF5 writer leaves no HDF5 object open after the error.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstdlib>

#include "checkpoint/process_util.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/final_state.hpp"
#include "io/h5_file.hpp"
#include "io/h5md.hpp"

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
snapshots = true
)";

Env full_disk(const std::string& pattern, long long free) {
  return {{"LD_PRELOAD", GRANGAS_FULL_DISK_SHIM},
          {"GRANGAS_TEST_FULL_DISK", pattern + ":" + std::to_string(free)}};
}

size_t lines(const std::string& s) {
  return size_t(std::count(s.begin(), s.end(), '\n'));
}

class FullDiskWriters : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = fresh_run_dir("fdw", kConfig);
    dir_ = cfg_.parent_path();
  }
  void TearDown() override {
    ::unsetenv("GRANGAS_TEST_FULL_DISK");
    if (!HasFailure()) fs::remove_all(dir_);
  }
  // The reference summary of the run without a full disk (computed once per test).
  nlohmann::json reference() {
    const fs::path ref = dir_ / "ref";
    if (!fs::exists(ref / "summary.json")) {
      EXPECT_EQ(run({GRANGAS_EXE, "run", cfg_.string(), "--out", ref.string(), "--quiet"},
                    dir_ / "ref.log"),
                0);
    }
    return physics(ref / "summary.json");
  }
  // `grangas run` on a disk that is full for `pattern` after `free` bytes: one line naming
  // `file` (a path in the run directory), exit 1; then resumed with room, the reference run.
  void full_then_resume(const std::string& pattern, long long free, const std::string& file) {
    SCOPED_TRACE(pattern + ":" + std::to_string(free));
    const fs::path out = dir_ / ("out_" + std::to_string(++runs_));
    const fs::path log = dir_ / ("full_" + std::to_string(runs_) + ".log");
    EXPECT_EQ(run({GRANGAS_EXE, "run", cfg_.string(), "--out", out.string(), "--quiet"}, log,
                  full_disk(pattern, free)),
              1);
    const std::string err = slurp(log);
    EXPECT_TRUE(err.ends_with(" while writing " + (out / file).string() + "\n")) << err;
    EXPECT_EQ(err.rfind("grangas: error: no space left on ", 0), 0u) << err;
    EXPECT_EQ(lines(err), 1u) << err;
    EXPECT_FALSE(fs::exists(out / "summary.json"));
    const fs::path rlog = dir_ / ("resume_" + std::to_string(runs_) + ".log");
    ASSERT_EQ(run({GRANGAS_EXE, "run", "--resume", out.string(), "--quiet"}, rlog), 0)
        << slurp(rlog);
    EXPECT_EQ(physics(out / "summary.json").dump(2), reference().dump(2));
    for (const char* f : {"results.h5", "final.h5", "trajectory.h5"})
      EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  fs::path dir_, cfg_;
  int runs_ = 0;
};

TEST_F(FullDiskWriters, EachWriterOfARunIsOneLineAndResumes) {
  full_then_resume("results.h5", 0, "results.h5");
  full_then_resume("results.h5", 3000, "results.h5");  // part of the file fits
  full_then_resume("final.h5", 0, "final.h5");
  full_then_resume("final.h5", 3000, "final.h5");
  full_then_resume("summary.json", 0, "summary.json");
  full_then_resume("checkpoint", 0, "checkpoint.bin");
  full_then_resume("trajectory.h5", 0, "trajectory.h5.part");  // its empty layout
  // Its layout fits (76 kB), then not the reservation of the cuts on opening (64 kB), not the
  // first frame (15.6 kB of raw data and 64 kB), or not the second (each reserves its space first).
  for (long long free : {40'000, 100'000, 160'000, 175'000})
    full_then_resume("trajectory.h5", free, "trajectory.h5.part");
}

// In-process: the error, and no HDF5 object left open (which HDF5's shutdown crashed on).
TEST_F(FullDiskWriters, HdfWritersLeaveNothingOpen) {
  Snapshot snap;
  snap.box_length = 10;
  for (uint32_t i = 0; i < 200; ++i) {
    snap.pos.push_back({0.04 * i, 1, 2});
    snap.vel.push_back({1, 0, 0});
    snap.id.push_back(i);
  }
  ASSERT_EQ(h5::open_objects(), 0);
  for (long long free : {0, 2000, 20'000}) {
    ::setenv("GRANGAS_TEST_FULL_DISK", (dir_.string() + ":" + std::to_string(free)).c_str(), 1);
    EXPECT_THROW(write_final_state(dir_, snap, "x = 1\n"), NoSpaceError) << free;
    EXPECT_EQ(h5::open_objects(), 0) << free;
    EXPECT_FALSE(fs::exists(dir_ / "final.h5"));
    ::setenv("GRANGAS_TEST_FULL_DISK", (dir_.string() + ":" + std::to_string(free)).c_str(), 1);
    try {
      H5mdWriter w(dir_ / "trajectory.h5", 10, 200, "test");
      for (int k = 0; k < 40; ++k) w.append(snap);
      ADD_FAILURE() << "the trajectory fits in " << free << " bytes";
    } catch (const NoSpaceError& e) {
      EXPECT_NE(std::string(e.what()).find("trajectory.h5.part"), std::string::npos) << e.what();
    }
    EXPECT_EQ(h5::open_objects(), 0) << free;
    ::setenv("GRANGAS_TEST_FULL_DISK", (dir_.string() + ":" + std::to_string(free)).c_str(), 1);
    try {
      h5::File f((dir_ / "t.h5").string());
      f.write_1d("g", "x", std::vector<double>(5000, 1.0));
      f.attr_string("g/x", "a", "b");
      f.close();
      ADD_FAILURE() << "t.h5 fits in " << free << " bytes";
    } catch (const NoSpaceError& e) {
      EXPECT_NE(std::string(e.what()).find("t.h5"), std::string::npos) << e.what();
    }
    EXPECT_EQ(h5::open_objects(), 0) << free;
    EXPECT_FALSE(fs::exists(dir_ / "t.h5"));
  }
  // A trajectory that met a full disk after some frames keeps them in its .part.
  ::setenv("GRANGAS_TEST_FULL_DISK", (dir_.string() + ":400000").c_str(), 1);
  std::size_t written = 0;
  try {
    H5mdWriter w(dir_ / "trajectory.h5", 10, 200, "test");
    for (int k = 0; k < 40; ++k, ++written) w.append(snap);
  } catch (const NoSpaceError&) {
  }
  ::unsetenv("GRANGAS_TEST_FULL_DISK");
  ASSERT_GT(written, 0u);
  EXPECT_EQ(H5mdReader(dir_ / "trajectory.h5.part").frames(), written);
  EXPECT_EQ(h5::open_objects(), 0);
}

// A disk whose space runs out at write-back: the atomic write's fsync fails with ENOSPC, which
// is the same NoSpaceError as a failed write (a sweep keeps such a point pending and retries
// it), the target is left as it was and no temporary stays.
TEST_F(FullDiskWriters, AFullDiskMetAtFsyncIsNoSpaceError) {
  write_file_atomic(dir_ / "kept.txt", "before");
  ::setenv("GRANGAS_TEST_FULL_DISK", (dir_.string() + ":fsync").c_str(), 1);
  EXPECT_THROW(write_file_atomic(dir_ / "kept.txt", "after"), NoSpaceError);
  ::unsetenv("GRANGAS_TEST_FULL_DISK");
  EXPECT_EQ(slurp(dir_ / "kept.txt"), "before");
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_FALSE(is_atomic_temporary(entry.path().filename().string())) << entry.path();
}

const char* kSweep = R"(
[base.system]
n_particles = 300
[base.run]
equilibration = 5
data_sets = 4
data_set_interval = 5
[base.output]
checkpoint_seconds = 0.01
[grid]
"run.seed" = [1, 2]
)";

// A sweep whose points meet a full disk: each is recorded as failed with the line, keeps its
// checkpoints and writes no summary.json, and the next sweep with room finishes them all.
TEST_F(FullDiskWriters, SweepPointsOnAFullDiskAreRetried) {
  std::ofstream(dir_ / "sweep.toml") << kSweep;
  const fs::path out = dir_ / "sweep";
  const std::vector<std::string> args = {GRANGAS_EXE, "sweep",      (dir_ / "sweep.toml").string(),
                                         "--out",     out.string(), "--quiet"};
  EXPECT_EQ(run(args, dir_ / "s1.log", full_disk("results.h5", 0)), 1) << slurp(dir_ / "s1.log");
  const std::string csv = slurp(out / "sweep.csv");
  for (const char* p : {"seed=1", "seed=2"}) {
    EXPECT_FALSE(fs::exists(out / p / "summary.json")) << p;
    EXPECT_TRUE(fs::exists(out / p / "checkpoint.bin")) << p;
  }
  EXPECT_NE(csv.find("failed,1,no space left on "), std::string::npos) << csv;
  EXPECT_EQ(run(args, dir_ / "s2.log"), 0) << slurp(dir_ / "s2.log");
  EXPECT_EQ(slurp(out / "sweep.csv").find("failed"), std::string::npos) << slurp(out / "sweep.csv");

  // The table itself on a full disk after the first one: every point still runs, and the
  // sweep ends with the one line naming sweep.h5 (or sweep.csv).
  const fs::path out2 = dir_ / "sweep2";
  std::vector<std::string> args2 = args;
  args2[4] = out2.string();
  EXPECT_EQ(run(args2, dir_ / "s3.log", full_disk("sweep.h5", 0)), 1);
  const std::string err = slurp(dir_ / "s3.log");
  EXPECT_EQ(lines(err), 1u) << err;
  EXPECT_NE(err.find("no space left on "), std::string::npos) << err;
  EXPECT_NE(err.find("sweep.h5"), std::string::npos) << err;
  const fs::path out3 = dir_ / "sweep3";
  args2[4] = out3.string();
  EXPECT_EQ(run(args2, dir_ / "s4.log", full_disk("sweep.h5", 12000)), 1);
  const std::string err4 = slurp(dir_ / "s4.log");
  EXPECT_EQ(lines(err4), 1u) << err4;
  EXPECT_NE(err4.find("sweep.h5"), std::string::npos) << err4;
  for (const char* p : {"seed=1", "seed=2"})
    EXPECT_TRUE(fs::exists(out3 / p / "summary.json")) << p;
}

}  // namespace
}  // namespace grangas
