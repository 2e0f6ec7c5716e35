// A stop honoured at any moment: on a run whose data-set intervals last
// seconds, a SIGTERM mid-interval ends the run within about a second, exit 143, with a
// checkpoint of that very moment (a data set or an equilibration stage under way); the
// resumed run gives the uninterrupted run's summary and results.h5 datasets bit for bit; the
// interrupted run never prints "done"; checkpoints are written mid-interval by wall time.
#include <gtest/gtest.h>

#include "checkpoint/process_util.hpp"
#include "run/checkpoint.hpp"

namespace grangas {
namespace {

using namespace testing_util;

// Slow on purpose: 2 data sets of 1000 tau, N = 300 (~150,000 collisions each, ~0.5 s).
const char* kSlowConfig = R"(
[system]
n_particles = 300
restitution = 0.7
[run]
equilibration = 5
data_sets = 2
data_set_interval = 1000
seed = 5
[output]
checkpoint_seconds = 0.05
progress_seconds = 0.1
)";

class StopAnywhere : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("grangas_stop_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    cfg_ = dir_ / "run.toml";
    std::ofstream(cfg_) << kSlowConfig;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_, cfg_;
};

TEST_F(StopAnywhere, SigtermMidIntervalResumesBitForBit) {
  const fs::path ref = dir_ / "ref", out = dir_ / "stopped";
  ASSERT_EQ(
      run({GRANGAS_EXE, "run", cfg_.string(), "--out", ref.string(), "--quiet"}, dir_ / "ref.log"),
      0)
      << slurp(dir_ / "ref.log");
  // Not quiet: the progress lines go to the log, and "done" must not be among them.
  const pid_t pid =
      spawn({GRANGAS_EXE, "run", cfg_.string(), "--out", out.string()}, dir_ / "stopped.log");
  // The first wall-clock checkpoint falls inside equilibration or the first data set.
  ASSERT_TRUE(wait_for_file(out / "checkpoint.prev.bin", pid, 60)) << slurp(dir_ / "stopped.log");
  const auto t_kill = std::chrono::steady_clock::now();
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 143) << slurp(dir_ / "stopped.log");
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_kill).count();
  EXPECT_LT(took, 2.0) << "a stop must be honoured within a second or two";
  const std::string log = slurp(dir_ / "stopped.log");
  EXPECT_EQ(log.find("done"), std::string::npos) << log;
  EXPECT_NE(log.find("interrupted"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "summary.json"));

  const ReplicaState st =
      decode_checkpoint(slurp(out / "checkpoint.bin"), (out / "checkpoint.bin").string());
  EXPECT_TRUE(st.in_set || st.eq.in_stage) << "the stop checkpoint is not mid-interval";
  EXPECT_FALSE(st.engine_state.empty());

  EXPECT_EQ(run({GRANGAS_EXE, "run", "--resume", out.string(), "--quiet"}, dir_ / "resume.log"), 0)
      << slurp(dir_ / "resume.log");
  EXPECT_EQ(physics(ref / "summary.json").dump(2), physics(out / "summary.json").dump(2));
  const auto da = h5_datasets(ref / "results.h5"), db = h5_datasets(out / "results.h5");
  EXPECT_GT(da.size(), 10u);
  ASSERT_EQ(da.size(), db.size());
  for (const auto& [name, bytes] : da) EXPECT_TRUE(db.at(name) == bytes) << name;
}

// A data-set interval the double-precision clock cannot reach is refused up front.
TEST_F(StopAnywhere, UnreachableDataSetIntervalIsRefused) {
  std::string text = kSlowConfig;
  text.replace(text.find("data_set_interval = 1000"), 24, "data_set_interval = 1e300");
  std::ofstream(cfg_, std::ios::trunc) << text;
  const fs::path out = dir_ / "never";
  EXPECT_EQ(run({GRANGAS_EXE, "run", cfg_.string(), "--out", out.string(), "--quiet"},
                dir_ / "never.log"),
            2);
  const std::string err = slurp(dir_ / "never.log");
  EXPECT_NE(err.find("run.data_set_interval"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(out / "config.toml"));
}

// A kick interval too small to simulate is refused up front with its range,
// instead of a false collapse after minutes.
TEST_F(StopAnywhere, TinyKickIntervalIsRefusedWithItsRange) {
  std::ofstream(cfg_, std::ios::app) << "[forcing]\nkick_interval = 1e-12\n";
  const fs::path out = dir_ / "kicks";
  EXPECT_EQ(run({GRANGAS_EXE, "run", cfg_.string(), "--out", out.string(), "--quiet"},
                dir_ / "kicks.log"),
            2);
  const std::string err = slurp(dir_ / "kicks.log");
  EXPECT_NE(err.find("forcing.kick_interval = 1e-12 is outside the allowed range [0.0001, 0.2]"),
            std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

}  // namespace
}  // namespace grangas
