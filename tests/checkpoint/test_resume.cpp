// Whole runs of the grangas binary, stopped and resumed: a run stopped by SIGTERM, and one
// killed by SIGKILL at moments drawn from a fixed seed, give after `grangas run --resume`
// the summary (less wall-clock fields) and the results.h5 datasets of the uninterrupted run
// bit for bit; a run whose checkpoints are all damaged is refused (exit 2) and nothing in its
// directory changes; a damaged newest checkpoint falls back to the previous one.
#include <gtest/gtest.h>

#include <random>

#include "checkpoint/process_util.hpp"

namespace grangas {
namespace {

using namespace testing_util;

const char* kConfig = R"(
[system]
n_particles = 500
restitution = 0.7
[run]
equilibration = 20
data_sets = 16
data_set_interval = 5
seed = 11
[output]
checkpoint_seconds = 0.001
)";

class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = testing_util::fresh_run_dir("resume", kConfig);
    dir_ = cfg_.parent_path();
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::vector<std::string> run_args(const fs::path& out) const {
    return {GRANGAS_EXE, "run", cfg_.string(), "--out", out.string(), "--quiet"};
  }
  std::vector<std::string> resume_args(const fs::path& out) const {
    return {GRANGAS_EXE, "run", "--resume", out.string(), "--quiet"};
  }
  // The uninterrupted run, once per test.
  fs::path reference() {
    const fs::path ref = dir_ / "ref";
    EXPECT_EQ(run(run_args(ref), dir_ / "ref.log"), 0) << slurp(dir_ / "ref.log");
    return ref;
  }
  void expect_same_run(const fs::path& a, const fs::path& b) {
    EXPECT_EQ(physics(a / "summary.json").dump(2), physics(b / "summary.json").dump(2));
    const auto da = h5_datasets(a / "results.h5"), db = h5_datasets(b / "results.h5");
    EXPECT_GT(da.size(), 10u);
    ASSERT_EQ(da.size(), db.size());
    for (const auto& [name, bytes] : da) EXPECT_TRUE(db.at(name) == bytes) << name;
  }
  fs::path dir_, cfg_;
};

TEST_F(Resume, StoppedBySigtermThenResumedEqualsUninterrupted) {
  const fs::path ref = reference(), out = dir_ / "stopped";
  const pid_t pid = spawn(run_args(out), dir_ / "stopped.log");
  // Stop once two checkpoints exist (checkpoint_seconds is tiny: one per boundary).
  ASSERT_TRUE(wait_for_file(out / "checkpoint.prev.bin", pid, 60));
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 143) << slurp(dir_ / "stopped.log");
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_NE(slurp(out / "run.log").find("grangas run --resume"), std::string::npos);
  EXPECT_EQ(run(resume_args(out), dir_ / "resume.log"), 0) << slurp(dir_ / "resume.log");
  EXPECT_NE(slurp(out / "run.log").find("resuming from checkpoint.bin"), std::string::npos);
  expect_same_run(ref, out);
}

TEST_F(Resume, KilledAtRandomMomentsThenResumedEqualsUninterrupted) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path ref = reference(), out = dir_ / "killed";
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::mt19937_64 rng(20240601);  // fixed seed: the kill moments
  std::uniform_real_distribution<double> moment(0.1 * full, 0.9 * full);
  std::vector<std::string> args = run_args(out);
  for (int round = 0; round < 3; ++round) {
    const pid_t pid = spawn(args, dir_ / "killed.log");
    std::this_thread::sleep_for(std::chrono::duration<double>(moment(rng)));
    ::kill(pid, SIGKILL);
    wait_exit(pid);
    args = resume_args(out);
    if (fs::exists(out / "summary.json")) break;  // the run was faster than the kill
  }
  if (!fs::exists(out / "summary.json")) {
    EXPECT_EQ(run(args, dir_ / "resume.log"), 0) << slurp(dir_ / "resume.log");
  }
  // The kills fall between 10 % and 90 % of the run: at least one resume found a checkpoint.
  EXPECT_NE(slurp(out / "run.log").find("resuming from"), std::string::npos);
  expect_same_run(ref, out);
}

TEST_F(Resume, AllCheckpointsDamagedIsRefusedAndNothingChanges) {
  const fs::path out = dir_ / "damaged";
  fs::create_directories(out);
  fs::copy_file(cfg_, out / "config.toml");
  std::ofstream(out / "run.log") << "earlier\n";
  std::ofstream(out / "checkpoint.bin") << "GRGSCKPT this is not a checkpoint";
  std::ofstream(out / "checkpoint.prev.bin") << "";
  const auto before = fs::last_write_time(out / "run.log");
  EXPECT_EQ(run(resume_args(out), dir_ / "damaged.log"), 2);
  const std::string err = slurp(dir_ / "damaged.log");
  EXPECT_NE(err.find("is corrupt"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(slurp(out / "checkpoint.bin"), "GRGSCKPT this is not a checkpoint");
  EXPECT_EQ(fs::file_size(out / "checkpoint.prev.bin"), 0u);
  EXPECT_EQ(fs::last_write_time(out / "run.log"), before);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST_F(Resume, DamagedNewestCheckpointFallsBackToThePreviousOne) {
  const fs::path ref = reference(), out = dir_ / "fallback";
  const pid_t pid = spawn(run_args(out), dir_ / "fallback.log");
  ASSERT_TRUE(wait_for_file(out / "checkpoint.prev.bin", pid, 60));
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 143);
  // Flip one byte of the newest checkpoint, and truncate nothing else.
  std::string bytes = slurp(out / "checkpoint.bin");
  bytes[bytes.size() / 3] ^= 0x40;
  std::ofstream(out / "checkpoint.bin", std::ios::binary | std::ios::trunc) << bytes;
  const std::string prev = slurp(out / "checkpoint.prev.bin");
  EXPECT_EQ(run(resume_args(out), dir_ / "resume.log"), 0) << slurp(dir_ / "resume.log");
  EXPECT_NE(slurp(out / "run.log").find("using the previous checkpoint"), std::string::npos);
  expect_same_run(ref, out);
  (void)prev;
}

TEST_F(Resume, ResumeOfADirectoryWithoutARunIsBadInput) {
  EXPECT_EQ(run(resume_args(dir_ / "nothing"), dir_ / "none.log"), 2);
  EXPECT_EQ(run({GRANGAS_EXE, "run", cfg_.string(), "--resume", dir_.string()}, dir_ / "both.log"),
            2);
}

}  // namespace
}  // namespace grangas
