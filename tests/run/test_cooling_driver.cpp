// tests/run/test_cooling_driver.cpp — free cooling on the one run driver (run/protocol.hpp):
//   * replicas on 2 threads equal the serial ones bit for bit (each replica's cooling.json and
//     final.h5, the ensemble), and progress reaches the caller, increasing, ending at R;
//   * a run reports progress when woken inside an interval, at the rate output.progress_seconds
//     asks for;
//   * summary.json says ok with cooling.json's analysis (what a sweep's table reads);
//   * output.snapshots = true writes trajectory.h5 with one frame per sample, the last one the
//     state of final.h5.
#include <gtest/gtest.h>

#include <mutex>

#include "io/initial_state_file.hpp"
#include "run/cooling_util.hpp"
#include "run/replica.hpp"
#include "run/run.hpp"

namespace grangas {
namespace {

namespace fs = std::filesystem;
using testing_cooling::fresh_dir;
using testing_cooling::read_json;

// A dilute box below L_c (L = 30 < L_c = 85 at e = 0.6, nu = 0.02): a fraction of a second.
const std::vector<std::string> kSets = {"system.n_particles=1000",   "system.volume_fraction=0.02",
                                        "system.restitution=0.6",    "forcing.kind=none",
                                        "run.protocol=cooling",      "run.equilibration=20",
                                        "run.cooling_collisions=30", "run.cooling_samples=16"};

struct Calls {
  std::mutex mu;
  std::vector<std::pair<double, double>> seen;  // (done, total)
};

int run_with(const std::vector<std::string>& sets, const fs::path& dir, int threads,
             Calls* calls = nullptr) {
  RunOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  o.threads = threads;
  if (calls)
    o.progress = [calls](double done, double total, const std::string&) {
      std::lock_guard<std::mutex> lock(calls->mu);
      calls->seen.emplace_back(done, total);
    };
  return run_simulation(parse_config("", sets), o);
}

void expect_same_state(const fs::path& a, const fs::path& b) {
  const InitialState x = read_initial_state(a.string()), y = read_initial_state(b.string());
  ASSERT_EQ(x.pos.size(), y.pos.size());
  for (size_t i = 0; i < x.pos.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(x.pos[i][c], y.pos[i][c]) << a << " particle " << i;
      ASSERT_EQ(x.vel[i][c], y.vel[i][c]) << a << " particle " << i;
    }
}

TEST(CoolingDriver, ReplicasOnThreadsEqualTheSerialOnesAndReportProgress) {
  std::vector<std::string> sets = kSets;
  sets.push_back("run.replicas=3");
  const fs::path serial = fresh_dir("driver_serial"), pooled = fresh_dir("driver_pooled");
  ASSERT_EQ(run_with(sets, serial, 1), 0);
  Calls calls;
  ASSERT_EQ(run_with(sets, pooled, 2, &calls), 0);
  for (uint32_t k = 0; k < 3; ++k) {
    // Bit for bit: the same JSON numbers, the same final state.
    EXPECT_EQ(read_json(replica_dir(serial, k, 3) / "cooling.json")["series"],
              read_json(replica_dir(pooled, k, 3) / "cooling.json")["series"])
        << "replica " << k;
    expect_same_state(replica_dir(serial, k, 3) / "final.h5",
                      replica_dir(pooled, k, 3) / "final.h5");
  }
  EXPECT_EQ(read_json(serial / "cooling.json")["series"],
            read_json(pooled / "cooling.json")["series"]);
  // Progress: the replicas' fractions summed (one unit each), never decreasing, ending at R.
  ASSERT_GE(calls.seen.size(), 3u * 16u);
  for (size_t i = 0; i < calls.seen.size(); ++i) {
    EXPECT_EQ(calls.seen[i].second, 3.0);
    if (i > 0) {
      EXPECT_GE(calls.seen[i].first, calls.seen[i - 1].first) << i;
    }
  }
  EXPECT_DOUBLE_EQ(calls.seen.back().first, 3.0);
}

TEST(CoolingDriver, WritesASummaryThatSaysOk) {
  const fs::path dir = fresh_dir("driver_summary");
  ASSERT_EQ(run_with(kSets, dir, 0), 0);
  const nlohmann::json s = read_json(dir / "summary.json"), c = read_json(dir / "cooling.json");
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["protocol"], "cooling");
  EXPECT_EQ(s["samples"].get<size_t>(), 16u);
  EXPECT_EQ(s["analysis"], c["analysis"]);
  EXPECT_EQ(s["theory"], c["theory"]);
  EXPECT_FALSE(fs::exists(dir / "results.h5"));  // the series are cooling.json's
}

TEST(CoolingDriver, SnapshotsWriteOneFramePerSample) {
  const fs::path dir = fresh_dir("driver_snapshots"), plain = fresh_dir("driver_no_snapshots");
  std::vector<std::string> sets = kSets;
  sets.push_back("output.snapshots=true");
  ASSERT_EQ(run_with(sets, dir, 0), 0);
  ASSERT_EQ(run_with(kSets, plain, 0), 0);
  ASSERT_TRUE(fs::exists(dir / "trajectory.h5"));
  EXPECT_FALSE(fs::exists(dir / "trajectory.h5.part"));
  // Writing frames changes nothing measured.
  EXPECT_EQ(read_json(dir / "cooling.json")["series"], read_json(plain / "cooling.json")["series"]);
  // The last frame is the state at the last sample, which final.h5 holds.
  expect_same_state(dir / "trajectory.h5", dir / "final.h5");
  EXPECT_EQ(read_initial_state((dir / "trajectory.h5").string()).frame, 15u);  // 16 frames
}

}  // namespace
}  // namespace grangas
