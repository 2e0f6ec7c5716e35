// Locked run directories and stale temporaries: while a process holds
// DIR/.grangas.lock, run, run --resume, dsmc and analyze into DIR are refused with one line
// naming the holder's PID, exit 2; a lock left by a SIGKILLed run does not block its resume;
// `.NAME.tmp-*` files left by a killed atomic write are removed when the directory is opened.
#include <gtest/gtest.h>

#include "checkpoint/process_util.hpp"
#include "core/errors.hpp"
#include "io/run_dir_lock.hpp"

namespace grangas {
namespace {

using namespace testing_util;

const char* kConfig = R"(
[system]
n_particles = 100
restitution = 0.8
[run]
equilibration = 5
data_sets = 2
data_set_interval = 5
seed = 3
[output]
snapshots = true
)";

class Locks : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = testing_util::fresh_run_dir("locks", kConfig);
    dir_ = cfg_.parent_path();
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  // Runs `args` and expects the one-line refusal naming this process as the holder.
  void expect_refused(const std::vector<std::string>& args, const std::string& name) {
    const fs::path log = dir_ / (name + ".log");
    EXPECT_EQ(run(args, log), 2) << slurp(log);
    const std::string err = slurp(log);
    EXPECT_NE(err.find("is in use by grangas process " + std::to_string(::getpid())),
              std::string::npos)
        << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  fs::path dir_, cfg_;
};

TEST_F(Locks, EveryWritingCommandIsRefusedWhileTheLockIsHeld) {
  const fs::path held = dir_ / "held";
  {
    const RunDirLock lock(held);
    // In this process too: a second lock on the same directory is refused.
    EXPECT_THROW(RunDirLock{held}, InputError);
    expect_refused({GRANGAS_EXE, "run", cfg_.string(), "--out", held.string(), "--quiet"}, "run");
    expect_refused({GRANGAS_EXE, "dsmc", cfg_.string(), "--out", held.string(), "--quiet"}, "dsmc");
    EXPECT_FALSE(fs::exists(held / "config.toml"));  // nothing was written
  }
  // Released: the run goes through, then its resume and analyze are refused while held.
  EXPECT_EQ(
      run({GRANGAS_EXE, "run", cfg_.string(), "--out", held.string(), "--quiet"}, dir_ / "ok.log"),
      0)
      << slurp(dir_ / "ok.log");
  const fs::path analysis = dir_ / "analysis";
  {
    const RunDirLock lock(held);
    expect_refused({GRANGAS_EXE, "run", "--resume", held.string(), "--quiet"}, "resume");
    const RunDirLock lock2(analysis);
    expect_refused({GRANGAS_EXE, "analyze", held.string(), "--out", analysis.string(), "--quiet"},
                   "analyze");
  }
  EXPECT_EQ(run({GRANGAS_EXE, "analyze", held.string(), "--out", analysis.string(), "--quiet"},
                dir_ / "analyze_ok.log"),
            0)
      << slurp(dir_ / "analyze_ok.log");
}

// The kernel drops a flock with its holder: a SIGKILLed run's lock file (with its stale PID)
// does not block the resume, and a temporary it left behind is cleaned.
TEST_F(Locks, StaleLockAndTemporariesOfAKilledRunDoNotBlock) {
  const fs::path out = dir_ / "killed";
  std::string text = kConfig;
  text.replace(text.find("data_set_interval = 5"), 21, "data_set_interval = 400");
  std::ofstream(cfg_, std::ios::trunc) << text << "checkpoint_seconds = 0.01\n";
  const pid_t pid =
      spawn({GRANGAS_EXE, "run", cfg_.string(), "--out", out.string(), "--quiet"}, dir_ / "k.log");
  ASSERT_TRUE(wait_for_file(out / "checkpoint.bin", pid, 60)) << slurp(dir_ / "k.log");
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit(pid), 128 + SIGKILL);
  EXPECT_EQ(slurp(out / kLockFile), std::to_string(pid) + "\n");
  std::ofstream(out / ".config.toml.tmp-0123456789abcdef") << "half";
  std::ofstream(out / ".results.h5.tmp-42") << "half";
  std::ofstream(out / "keep.tmp-1") << "not ours";  // not the project's naming: kept
  EXPECT_EQ(run({GRANGAS_EXE, "run", "--resume", out.string(), "--quiet"}, dir_ / "r.log"), 0)
      << slurp(dir_ / "r.log");
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / ".config.toml.tmp-0123456789abcdef"));
  EXPECT_FALSE(fs::exists(out / ".results.h5.tmp-42"));
  EXPECT_TRUE(fs::exists(out / "keep.tmp-1"));
}

}  // namespace
}  // namespace grangas
