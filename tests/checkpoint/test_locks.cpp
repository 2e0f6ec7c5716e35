// Locked run directories and stale temporaries: while a process holds DIR/.grangas.lock, run,
// run --resume, dsmc and analyze into DIR are refused with one line naming the holder's PID,
// exit 2, and the lock file is left as it was; a finished run leaves no lock file; a lock left
// by a SIGKILLed run does not block its resume; the temporaries of the tool's own naming left
// by a killed atomic write are removed when the directory is opened, and no other file. A
// second sweep into a sweep directory in use is refused. Nothing is written through a symbolic
// link: a directory holding one is refused with one line, exit 2, its target untouched. A run
// of many replicas holds no descriptor per replica (it runs under `ulimit -n 64`).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "checkpoint/process_util.hpp"
#include "core/errors.hpp"
#include "io/run_dir_lock.hpp"
#include "run/run.hpp"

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
  std::ofstream(out / ".config.toml.grangas-tmp-0123456789abcdef") << "half";
  std::ofstream(out / ".summary.json.tmp-00112233445566ff") << "half";  // an earlier naming
  // Not the tool's naming: other programs' files, kept.
  const char* others[] = {".thesis.tex.tmp-autosave", ".results.h5.tmp-42", "keep.tmp-1",
                          ".x.grangas-tmp-0123", ".notes.tmp-0123456789ABCDEF"};
  for (const char* f : others) std::ofstream(out / f) << "not ours";
  EXPECT_EQ(run({GRANGAS_EXE, "run", "--resume", out.string(), "--quiet"}, dir_ / "r.log"), 0)
      << slurp(dir_ / "r.log");
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / ".config.toml.grangas-tmp-0123456789abcdef"));
  EXPECT_FALSE(fs::exists(out / ".summary.json.tmp-00112233445566ff"));
  for (const char* f : others) EXPECT_EQ(slurp(out / f), "not ours") << f;
  EXPECT_FALSE(fs::exists(out / kLockFile));  // a finished run leaves no lock
}

ino_t inode(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

// The lock file of a holder is left as it was by a refused command; a finished run, and a run
// refused after it took the lock, leave none; shared holders exclude an exclusive one.
TEST_F(Locks, RefusedCommandsLeaveTheLockAsItWasAndFinishedRunsLeaveNone) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(
      run({GRANGAS_EXE, "run", cfg_.string(), "--out", out.string(), "--quiet"}, dir_ / "a.log"), 0)
      << slurp(dir_ / "a.log");
  EXPECT_FALSE(fs::exists(out / kLockFile));
  {
    const RunDirLock lock(out);
    const std::string before = slurp(out / kLockFile);
    const ino_t ino = inode(out / kLockFile);
    expect_refused({GRANGAS_EXE, "run", "--resume", out.string(), "--quiet"}, "resume");
    EXPECT_EQ(slurp(out / kLockFile), before);
    EXPECT_EQ(inode(out / kLockFile), ino);
  }
  EXPECT_FALSE(fs::exists(out / kLockFile));
  // Refused once it held the lock (a checkpoint of another configuration): no lock left.
  std::string text = slurp(out / "config.toml");
  const std::size_t seed = text.find("\nseed ");
  ASSERT_NE(seed, std::string::npos) << text;
  text.replace(text.find('3', seed), 1, "5");
  std::ofstream(out / "config.toml", std::ios::trunc) << text;
  EXPECT_EQ(run({GRANGAS_EXE, "run", "--resume", out.string(), "--quiet"}, dir_ / "b.log"), 2)
      << slurp(dir_ / "b.log");
  EXPECT_FALSE(fs::exists(out / kLockFile));
  // Shared holders (mpirun ranks on one run directory) keep an exclusive one out.
  const fs::path shared = dir_ / "shared";
  {
    const RunDirLock a(shared, RunDirLock::Mode::Shared), b(shared, RunDirLock::Mode::Shared);
    EXPECT_THROW(RunDirLock{shared}, InputError);
  }
  const RunDirLock c(shared);
  EXPECT_THROW(RunDirLock(shared, RunDirLock::Mode::Shared), InputError);
}

// A link in the run directory is refused with one line, exit 2, and its target is untouched:
// the lock file, the log, a trajectory's .part (dangling links), a looping trajectory.h5.
TEST_F(Locks, NothingIsWrittenThroughALink) {
  const fs::path target = dir_ / "victim.txt";
  for (const char* name : {kLockFile, "run.log", "trajectory.h5.part", "replica-0/run.log"}) {
    SCOPED_TRACE(name);
    const fs::path out = dir_ / "links";
    fs::remove_all(out);
    fs::create_directories((out / name).parent_path());
    fs::remove(target);
    if (std::string(name) == kLockFile) std::ofstream(target) << "precious";
    fs::create_symlink(target, out / name);
    const fs::path log = dir_ / "link.log";
    fs::remove(log);
    EXPECT_EQ(run({GRANGAS_EXE, "run", cfg_.string(), "--out", out.string(), "--quiet", "--set",
                   "run.replicas=2"},
                  log),
              2)
        << slurp(log);
    const std::string err = slurp(log);
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("symbolic link"), std::string::npos) << err;
    if (std::string(name) == kLockFile)
      EXPECT_EQ(slurp(target), "precious");
    else
      EXPECT_FALSE(fs::exists(target));
    EXPECT_FALSE(fs::exists(out / "config.toml"));
  }
  // A finished run whose trajectory.h5 became a looping link: its resume and its analysis are
  // refused as bad input (exit 2), not an unexpected filesystem error.
  const fs::path done = dir_ / "done";
  ASSERT_EQ(
      run({GRANGAS_EXE, "run", cfg_.string(), "--out", done.string(), "--quiet"}, dir_ / "d.log"),
      0);
  fs::remove(done / "trajectory.h5");
  fs::create_symlink("trajectory.h5", done / "trajectory.h5");
  EXPECT_EQ(run({GRANGAS_EXE, "run", "--resume", done.string(), "--quiet"}, dir_ / "l1.log"), 2)
      << slurp(dir_ / "l1.log");
  EXPECT_EQ(run({GRANGAS_EXE, "analyze", done.string(), "--out", (dir_ / "an").string(), "--quiet"},
                dir_ / "l2.log"),
            2)
      << slurp(dir_ / "l2.log");
  for (const char* l : {"l1.log", "l2.log"}) {
    const std::string err = slurp(dir_ / l);
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("trajectory.h5"), std::string::npos) << err;
  }
}

// run.replicas = 100 under `ulimit -n 64`: no descriptor is held per replica.
TEST_F(Locks, ManyReplicasHoldNoDescriptorEach) {
  const fs::path out = dir_ / "many";
  const std::string cmd = std::string("ulimit -n 64 && exec '") + GRANGAS_EXE + "' run '" +
                          cfg_.string() + "' --out '" + out.string() +
                          "' --quiet --set run.replicas=100 --set run.data_sets=100 --set "
                          "system.n_particles=50 --set output.snapshots=false";
  EXPECT_EQ(run({"/bin/sh", "-c", cmd}, dir_ / "many.log"), 0) << slurp(dir_ / "many.log");
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

const char* kSweep = R"(
[base.system]
n_particles = 300
[base.run]
equilibration = 5
data_sets = 4
data_set_interval = 30
[base.output]
checkpoint_seconds = 0.01
[grid]
"run.seed" = [1, 2]
)";

// Two sweeps into one directory: the second is refused (one line naming the first, exit 2),
// and the first finishes every point.
TEST_F(Locks, ASecondSweepIntoTheSameDirectoryIsRefused) {
  std::ofstream(dir_ / "sweep.toml") << kSweep;
  const fs::path out = dir_ / "sweep";
  const std::vector<std::string> args = {GRANGAS_EXE, "sweep",      (dir_ / "sweep.toml").string(),
                                         "--out",     out.string(), "--quiet"};
  const pid_t first = spawn(args, dir_ / "first.log");
  ASSERT_TRUE(wait_for_file(out / "sweep.csv", first, 60)) << slurp(dir_ / "first.log");
  const fs::path log = dir_ / "second.log";
  EXPECT_EQ(run(args, log), 2) << slurp(log);
  const std::string err = slurp(log);
  EXPECT_NE(err.find("is in use by grangas process " + std::to_string(first)), std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(wait_exit(first), 0) << slurp(dir_ / "first.log");
  const std::string csv = slurp(out / "sweep.csv");
  EXPECT_EQ(csv.find("failed"), std::string::npos) << csv;
  EXPECT_FALSE(fs::exists(out / kLockFile));
}

// run.log is opened with O_NOFOLLOW each time a line is added, so a link put in its place after
// the directory was checked is refused (InputError), and its target is left as it was.
TEST_F(Locks, RunLogIsNeverWrittenThroughALinkMadeLater) {
  const fs::path target = dir_ / "elsewhere.txt";
  std::ofstream(target) << "not grangas's\n";
  fs::create_symlink(target, dir_ / "run.log");
  EXPECT_THROW(append_run_log(dir_, "a line"), InputError);
  EXPECT_EQ(slurp(target), "not grangas's\n");
  fs::remove(dir_ / "run.log");
  append_run_log(dir_, "a line");
  EXPECT_EQ(slurp(dir_ / "run.log"), "a line\n");
}

}  // namespace
}  // namespace grangas
