// tests/run/test_cooling_resume.cpp — the guarantees of steady runs, for free cooling:
//   * stopped (SIGTERM's flag, request_stop) at arbitrary moments, mid-interval included, with
//     a checkpoint every few ms, and resumed until done, a cooling run equals the
//     uninterrupted one bit for bit (cooling.json's series, final.h5's state);
//   * R = 2 replicas: each replica is the run of its replica seed, and the run directory's
//     cooling.json is their ensemble (mean and standard error per sample);
//   * R > 1 from one system.initial state is refused by name.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

#include "core/errors.hpp"
#include "io/initial_state_file.hpp"
#include "run/cooling_util.hpp"
#include "run/replica.hpp"
#include "run/stop.hpp"

namespace grangas {
namespace {

namespace fs = std::filesystem;
using testing_cooling::fresh_dir;
using testing_cooling::read_json;
using testing_cooling::run_cooling_json;

// A dilute box below L_c (L = 47 < L_c = 85 at e = 0.6, nu = 0.02): about a second of work.
const std::vector<std::string> kSets = {"system.n_particles=4000",   "system.volume_fraction=0.02",
                                        "system.restitution=0.6",    "forcing.kind=none",
                                        "run.protocol=cooling",      "run.equilibration=20",
                                        "run.cooling_collisions=40", "run.cooling_samples=30"};

void expect_same_series(const nlohmann::json& a, const nlohmann::json& b) {
  for (const char* key :
       {"time", "collisions_per_particle", "temperature", "a2", "a3", "collision_frequency",
        "mean_temperature", "shear_temperature", "density_contrast"})
    EXPECT_EQ(a["series"][key], b["series"][key]) << key;  // bit for bit: same JSON numbers
}

TEST(CoolingResume, StoppedAtArbitraryMomentsThenResumedEqualsUninterrupted) {
  const fs::path ref = fresh_dir("resume_ref"), out = fresh_dir("resume_stopped");
  const nlohmann::json want = run_cooling_json(kSets, ref);
  std::vector<std::string> sets = kSets;
  sets.push_back("output.checkpoint_seconds=0.003");  // checkpoints mid-interval
  RunOptions o;
  o.out_dir = out.string();
  o.quiet = true;
  // Stop after 0.05, 0.1, 0.15 ... s of each session, resume until the run is done.
  int sessions = 0, code = 0;
  const Config config = parse_config("", sets);
  do {
    clear_stop();
    std::atomic<bool> done{false};
    std::jthread stopper([&, delay = 0.05 * (1 + sessions)] {
      const auto t0 = std::chrono::steady_clock::now();
      while (!done &&
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < delay)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      if (!done) request_stop(SIGTERM);
    });
    try {
      code = sessions == 0 ? run_simulation(config, o) : resume_simulation(o);
    } catch (const std::exception& ex) {  // named (a joinable std::thread would terminate)
      done = true;
      FAIL() << "session " << sessions << " threw: " << ex.what();
    }
    done = true;
    stopper.join();
    ++sessions;
    if (code != 0) {
      EXPECT_EQ(code, 143);
      EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
      EXPECT_FALSE(fs::exists(out / "cooling.json"));  // nothing reported before the end
    }
  } while (code != 0 && sessions < 200);
  clear_stop();
  EXPECT_EQ(code, 0);
  EXPECT_GT(sessions, 1) << "never stopped: the test did not test a resume";
  expect_same_series(read_json(out / "cooling.json"), want);
  const InitialState a = read_initial_state((ref / "final.h5").string());
  const InitialState b = read_initial_state((out / "final.h5").string());
  ASSERT_EQ(a.pos.size(), b.pos.size());
  for (size_t i = 0; i < a.pos.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(a.pos[i][c], b.pos[i][c]);
      ASSERT_EQ(a.vel[i][c], b.vel[i][c]);
    }
  // A finished run resumed again changes nothing.
  o.out_dir = out.string();
  EXPECT_EQ(resume_simulation(o), 0);
  expect_same_series(read_json(out / "cooling.json"), want);
}

// Stopped at the first moment a stop is looked at: without an elastic equilibration that is
// just after the t = 0 sample, when the cooling engine has not moved yet. Its checkpoint must
// resume (a fresh engine's state had no cell lists and was refused as "cell lists
// inconsistent": the crash the arbitrary-moments test above hit about once in 15 runs).
TEST(CoolingResume, StoppedAtTheFirstSampleResumes) {
  std::vector<std::string> sets = kSets;
  for (const char* s : {"system.n_particles=1000", "run.equilibration=0", "run.cooling_samples=12"})
    sets = testing_util::with_set(sets, s);
  const nlohmann::json want = run_cooling_json(sets, fresh_dir("first_sample_ref"));
  const fs::path out = fresh_dir("first_sample_stopped");
  RunOptions o;
  o.out_dir = out.string();
  o.quiet = true;
  request_stop(SIGTERM);
  EXPECT_EQ(run_simulation(parse_config("", sets), o), 143);
  clear_stop();
  ASSERT_TRUE(fs::exists(out / "checkpoint.bin"));
  EXPECT_EQ(resume_simulation(o), 0);
  expect_same_series(read_json(out / "cooling.json"), want);
}

TEST(CoolingResume, ReplicasAreTheirSeedsRunsAndPoolIntoTheEnsemble) {
  std::vector<std::string> sets = kSets;
  for (const char* s : {"system.n_particles=1000", "run.cooling_samples=12"})
    sets = testing_util::with_set(sets, s);
  sets.push_back("run.seed=7");
  std::vector<std::string> two = sets;
  two.push_back("run.replicas=2");
  const fs::path dir = fresh_dir("replicas");
  const nlohmann::json ens = run_cooling_json(two, dir);
  EXPECT_EQ(ens["replicas"].get<int>(), 2);
  std::vector<nlohmann::json> reps;
  for (uint32_t k = 0; k < 2; ++k) {
    const nlohmann::json rk = read_json(replica_dir(dir, k, 2) / "cooling.json");
    // Replica k is the one-replica run of its replica seed.
    std::vector<std::string> one = sets;
    one.push_back("run.seed=" + std::to_string(replica_seed(7, k, 2)));
    expect_same_series(rk, run_cooling_json(one, fresh_dir("replica_seed_" + std::to_string(k))));
    reps.push_back(rk);
  }
  EXPECT_NE(reps[0]["series"]["temperature"], reps[1]["series"]["temperature"]);
  const size_t m = ens["series"]["temperature"].size();
  ASSERT_EQ(m, reps[0]["series"]["temperature"].size());
  for (size_t k = 0; k < m; ++k) {
    for (const char* key : {"temperature", "a2", "shear_temperature"}) {
      const double x = reps[0]["series"][key][k], y = reps[1]["series"][key][k];
      EXPECT_DOUBLE_EQ(ens["series"][key][k].get<double>(), 0.5 * (x + y)) << key << k;
      // Two values: the standard error of their mean is |x - y| / 2.
      EXPECT_NEAR(ens["series_error"][key][k].get<double>(), 0.5 * std::abs(x - y),
                  1e-12 * (std::abs(x) + std::abs(y)))
          << key << k;
    }
  }
}

TEST(CoolingResume, ReplicasFromOneInitialStateAreRefused) {
  const fs::path seed_run = fresh_dir("replicas_initial");
  run_cooling_json({"system.n_particles=100", "forcing.kind=none", "run.protocol=cooling",
                    "system.restitution=0.6", "run.cooling_collisions=1", "run.cooling_samples=3"},
                   seed_run);
  std::vector<std::string> sets = kSets;
  sets.erase(sets.begin(), sets.begin() + 2);  // N and the box come from the file
  sets.push_back("system.initial=\"" + (seed_run / "final.h5").string() + "\"");
  EXPECT_NO_THROW((void)parse_config("", sets));
  sets.push_back("run.replicas=2");
  try {
    (void)parse_config("", sets);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.rfind("run.replicas = 2 with run.protocol = \"cooling\" and system.initial", 0), 0u)
        << w;
  }
}

}  // namespace
}  // namespace grangas
