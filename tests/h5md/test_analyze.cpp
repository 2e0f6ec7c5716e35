// `grangas analyze` end to end on a hand-made run directory (config.toml, summary.json and a
// trajectory.h5 of synthetic frames): it reproduces a Sampler fed the same frames directly, bit
// for bit; it honours --set measure.speed_bin; it keeps the run's own summary fields; it refuses
// non-measure keys and directories without a trajectory with exit code 2, touching nothing.
// The library call (run/analyze.hpp's analyze_run) writes what the command writes and throws
// the InputError whose text the command prints.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/errors.hpp"
#include "h5md/trajectory_fixture.hpp"
#include "io/config.hpp"
#include "io/h5_file.hpp"
#include "io/h5md.hpp"
#include "measure/sampler.hpp"
#include "run/analyze.hpp"

namespace grangas {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kFrames = 4;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

class Analyze : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("grangas_analyze_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    run_ = dir_ / "run";
    fs::create_directories(run_);
    // A small box with correlations on (exact pairs and FFT), four frames.
    config_ = parse_config("", {"system.n_particles=1500", "system.volume_fraction=0.1",
                                "output.snapshots=true", "measure.threads=1"});
    std::ofstream(run_ / "config.toml") << to_toml(config_);
    std::ofstream(run_ / "summary.json")
        << R"({"temperature": {"mean": 1.01, "std": 0.02, "target": 1.0},
              "collision_frequency": {"mean": 0.5, "std": 0.01, "enskog": 0.49},
              "sonine": {"a2": {"mean": 123.0, "std": 0.0}}, "status": "ok"})";
    const double L = config_.system.box_length;
    const auto n = std::size_t(config_.system.n_particles);
    H5mdWriter w(run_ / "trajectory.h5", L, n, "test");
    for (std::size_t k = 0; k < kFrames; ++k) {
      frames_.push_back(test::shuffled_frame(n, L, k));
      w.append(frames_.back());
    }
    w.close();
  }
  void TearDown() override { fs::remove_all(dir_); }

  int grangas(const std::vector<std::string>& args, std::string* err = nullptr) const {
    std::string cmd = quote(GRANGAS_EXE);
    for (const std::string& a : args) cmd += " " + quote(a);
    cmd += " >/dev/null 2>" + quote((dir_ / "stderr.txt").string()) + " </dev/null";
    const int status = std::system(cmd.c_str());
    if (err) *err = slurp(dir_ / "stderr.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  // The Sampler fed the frames directly, as a run does (in the writer's input order).
  measure::Sampler direct(const MeasureConfig& m) const {
    measure::Sampler s(m, config_.system.box_length);
    for (const Snapshot& f : frames_) s.add(f);
    return s;
  }

  nlohmann::json summary(const fs::path& dir) const {
    return nlohmann::json::parse(slurp(dir / "summary.json"));
  }

  fs::path dir_, run_;
  Config config_;
  std::vector<Snapshot> frames_;
};

TEST_F(Analyze, ReproducesTheSamplerAndKeepsTheRunsFields) {
  const std::string before = slurp(run_ / "summary.json");
  ASSERT_EQ(grangas({"analyze", run_.string(), "--quiet"}), 0);
  const fs::path out = run_ / "analysis";
  ASSERT_TRUE(fs::exists(out / "results.h5"));
  const nlohmann::json got = summary(out);
  const nlohmann::json want = direct(config_.measure).summary_json();
  for (const char* key : {"sonine", "sonine_recursion", "sonine_histogram", "tail", "correlation",
                          "a1_check", "data_sets"})
    EXPECT_EQ(got[key], want[key]) << key;
  EXPECT_EQ(got["data_sets"], kFrames);
  EXPECT_TRUE(got["correlation"]["enabled"].get<bool>());
  // The run's own numbers stay; the run's directory is untouched.
  EXPECT_EQ(got["temperature"]["target"], 1.0);
  EXPECT_EQ(got["collision_frequency"]["enskog"], 0.49);
  EXPECT_EQ(got["status"], "ok");
  EXPECT_EQ(got["analysis"]["frames"], kFrames);
  EXPECT_EQ(slurp(run_ / "summary.json"), before);
  EXPECT_FALSE(fs::exists(run_ / "results.h5"));
}

TEST_F(Analyze, HonoursAChangedSpeedBin) {
  const fs::path out = dir_ / "coarse";
  ASSERT_EQ(grangas({"analyze", run_.string(), "--out", out.string(), "--set",
                     "measure.speed_bin=0.2", "--set", "measure.correlations=false", "-q"}),
            0);
  MeasureConfig m = config_.measure;
  m.speed_bin = 0.2;
  m.correlations = false;
  const nlohmann::json want = direct(m).summary_json();
  const nlohmann::json got = summary(out);
  EXPECT_EQ(got["sonine_histogram"], want["sonine_histogram"]);
  EXPECT_EQ(got["tail"], want["tail"]);
  EXPECT_NE(got["sonine_histogram"], direct(config_.measure).summary_json()["sonine_histogram"]);
  EXPECT_FALSE(got["correlation"]["enabled"].get<bool>());
  EXPECT_EQ(got["analysis"]["measure"]["speed_bin"], 0.2);
  // results.h5 has the coarse bins: speed_max / speed_bin = 30 of them.
  const hid_t f = H5Fopen((out / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(h5::dims(f, "distribution/c"), (std::vector<uint64_t>{30}));
  H5Fclose(f);
}

TEST_F(Analyze, PoolsTheReplicasTrajectoriesInReplicaOrder) {
  // Two replicas of two frames each: DIR/replica-k/trajectory.h5, pooled 0 then 1.
  config_ = parse_config(to_toml(config_), {"run.replicas=2"});
  std::ofstream(run_ / "config.toml") << to_toml(config_);
  fs::remove(run_ / "trajectory.h5");
  const double L = config_.system.box_length;
  const auto n = std::size_t(config_.system.n_particles);
  for (int k = 0; k < 2; ++k) {
    fs::create_directories(run_ / ("replica-" + std::to_string(k)));
    H5mdWriter w(run_ / ("replica-" + std::to_string(k)) / "trajectory.h5", L, n, "test");
    w.append(frames_[2 * k]);
    w.append(frames_[2 * k + 1]);
    w.close();
  }
  ASSERT_EQ(grangas({"analyze", run_.string(), "-q"}), 0);
  const nlohmann::json got = summary(run_ / "analysis");
  const nlohmann::json want = direct(config_.measure).summary_json();
  for (const char* key : {"sonine", "tail", "correlation", "data_sets"})
    EXPECT_EQ(got[key], want[key]) << key;
  EXPECT_EQ(got["analysis"]["trajectories"].size(), 2u);
  fs::remove(run_ / "replica-1" / "trajectory.h5");
  std::string err;
  EXPECT_EQ(grangas({"analyze", run_.string(), "--out", (dir_ / "x").string()}, &err), 2);
  EXPECT_NE(err.find("replica-1/trajectory.h5"), std::string::npos) << err;
}

TEST_F(Analyze, RefusesNonMeasureKeysAndTouchesNothing) {
  for (const char* set : {"system.restitution=0.9", "run.seed=3", "output.snapshots=false",
                          "measurex.speed_bin=0.2"}) {
    std::string err;
    EXPECT_EQ(grangas({"analyze", run_.string(), "--set", set}, &err), 2) << set;
    const std::string key = std::string(set).substr(0, std::string(set).find('='));
    EXPECT_NE(err.find(key), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << err;
  }
  std::string err;
  EXPECT_EQ(grangas({"analyze", run_.string(), "--set", "measure.speed_bin=7"}, &err), 2);
  EXPECT_NE(err.find("measure.speed_bin"), std::string::npos) << err;
  EXPECT_EQ(grangas({"analyze", run_.string(), "--out", run_.string()}, &err), 2);
  EXPECT_NE(err.find("run directory itself"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(run_ / "analysis"));
}

TEST_F(Analyze, ExplainsAMissingTrajectory) {
  fs::remove(run_ / "trajectory.h5");
  std::string err;
  EXPECT_EQ(grangas({"analyze", run_.string()}, &err), 2);
  EXPECT_NE(err.find("output.snapshots = true"), std::string::npos) << err;
  EXPECT_EQ(grangas({"analyze", (dir_ / "nowhere").string()}, &err), 2);
  EXPECT_NE(err.find("not a directory"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(run_ / "analysis"));
}

// Element `index` of dataset `name` in `file` set to `value` (in place, through HDF5).
void poke(const fs::path& file, const std::string& name, std::size_t index, double value) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  ASSERT_GE(d, 0) << name;
  const hid_t space = H5Dget_space(d);
  std::vector<double> all(std::size_t(H5Sget_simple_extent_npoints(space)));
  ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data()), 0);
  all.at(index) = value;
  ASSERT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data()), 0);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}

// A damaged frame is refused with the checks of system.initial, never measured: a NaN
// position, a NaN box edge of a later frame, an id twice in engine_order, two overlapping
// spheres, a position outside the box (exit 2, one line naming the trajectory and the frame,
// nothing written). They were measured before, with changed results.
TEST_F(Analyze, RefusesDamagedFrames) {
  const fs::path traj = run_ / "trajectory.h5";
  const std::string good = slurp(traj);
  const auto n = std::size_t(config_.system.n_particles);
  const double L = config_.system.box_length;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string pos = "particles/all/position/value", box = "particles/all/box/edges/value",
                    order = "particles/all/engine_order/value";
  // position/value is [frame][id][xyz]; box edges [frame][3 x 3]; engine_order [frame][row].
  const std::vector<std::tuple<std::string, std::string, std::size_t, double, std::string>> cases =
      {{"NaN position", pos, (2 * n + 5) * 3, nan, "frame 2: particle 5 has position (nan"},
       {"NaN box edge", box, 1 * 9 + 4, nan, "box edges"},
       {"id twice", order, 1 * n + 1, double(frames_[1].id[0]), "twice"},
       {"overlap", pos, (3 * n + 7) * 3, 0.0, "overlap"},
       {"outside", pos, (0 * n + 9) * 3 + 2, L + 0.5, "outside the box"}};
  for (const auto& [what, name, index, value, says] : cases) {
    std::ofstream(traj, std::ios::binary) << good;
    if (what == "overlap") {  // particle 7 onto particle 8, a quarter diameter apart
      const Snapshot byid = test::sorted_by_id(frames_[3]);
      for (int k = 0; k < 3; ++k)
        poke(traj, pos, (3 * n + 7) * 3 + k,
             k == 0 ? std::fmod(byid.pos[8][0] + 0.25, L) : byid.pos[8][k]);
    } else {
      poke(traj, name, index, value);
    }
    std::string err;
    EXPECT_EQ(grangas({"analyze", run_.string()}, &err), 2) << what;
    EXPECT_NE(err.find("trajectory.h5"), std::string::npos) << what << ": " << err;
    EXPECT_NE(err.find(says), std::string::npos) << what << ": " << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << what << ": " << err;
    EXPECT_FALSE(fs::exists(run_ / "analysis")) << what;
  }
  std::ofstream(traj, std::ios::binary) << good;
  EXPECT_EQ(grangas({"analyze", run_.string(), "-q"}), 0);
}

TEST_F(Analyze, TheLibraryCallWritesWhatTheCommandWrites) {
  const std::vector<std::string> sets = {"measure.speed_bin=0.2", "measure.sonine_order=6"};
  AnalyzeOptions o;
  o.out_dir = dir_ / "lib";
  o.overrides = sets;
  o.quiet = true;
  const AnalyzeResult r = analyze_run(run_, o);
  EXPECT_EQ(r.out_dir, dir_ / "lib");
  EXPECT_EQ(r.frames, kFrames);
  ASSERT_EQ(r.trajectories.size(), 1u);
  EXPECT_EQ(r.trajectories[0], fs::absolute(run_ / "trajectory.h5").lexically_normal());
  ASSERT_EQ(grangas({"analyze", run_.string(), "-q", "--out", (dir_ / "cli").string(), "--set",
                     sets[0], "--set", sets[1]}),
            0);
  // The same summary byte for byte (it names the same source and trajectories), and the same
  // numbers in results.h5.
  EXPECT_EQ(slurp(dir_ / "lib" / "summary.json"), slurp(dir_ / "cli" / "summary.json"));
  const hid_t a = H5Fopen((dir_ / "lib" / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t b = H5Fopen((dir_ / "cli" / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  for (const char* d : {"distribution/c", "distribution/f/mean", "distribution/f/per_set",
                        "sonine/orthogonality/per_set"})
    EXPECT_EQ(h5::read_f64(a, d), h5::read_f64(b, d)) << d;
  H5Fclose(a);
  H5Fclose(b);
  // Bad input: the InputError the command prints after "grangas: error: ", nothing written.
  o.out_dir = dir_ / "refused";
  o.overrides = {"system.restitution=0.9"};
  std::string err;
  EXPECT_EQ(
      grangas({"analyze", run_.string(), "--out", o.out_dir.string(), "--set", o.overrides[0]},
              &err),
      2);
  try {
    analyze_run(run_, o);
    ADD_FAILURE() << "analyze_run accepted system.restitution";
  } catch (const InputError& e) {
    EXPECT_EQ(err, std::string("grangas: error: ") + e.what() + "\n");
  }
  EXPECT_FALSE(fs::exists(o.out_dir));
}

}  // namespace
}  // namespace grangas
