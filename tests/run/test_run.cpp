// Whole runs through run_simulation: the steady state hits the target temperature, the power
// books balance, and the same config and seed give the same summary bit for bit (also on
// another number of engine threads).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/config.hpp"
#include "run/run.hpp"
#include "util/test_util.hpp"  // fresh_dir: a directory of this process

namespace grangas {
namespace {

namespace fs = std::filesystem;

nlohmann::json run_once(const std::vector<std::string>& sets, const std::string& name,
                        int engine_threads = 0) {
  const fs::path dir = testing_util::fresh_dir("test_run_" + name);
  Config c = parse_config("", sets);
  RunOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  o.engine_threads = engine_threads;
  EXPECT_EQ(run_simulation(c, o), 0);
  std::ifstream in(dir / "summary.json");
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(fs::exists(dir / "results.h5"));
  EXPECT_TRUE(fs::exists(dir / "config.toml"));
  EXPECT_TRUE(fs::exists(dir / "run.log"));
  return j;
}

const std::vector<std::string> kSmall = {"system.n_particles=1000", "run.data_sets=12",
                                         "run.data_set_interval=5", "run.equilibration=40",
                                         "engine.check_overlaps=true"};

TEST(Run, HeatedSteadyStateHitsTargetAndBalances) {
  auto sets = kSmall;
  sets.push_back("system.restitution=0.6");
  const nlohmann::json j = run_once(sets, "steady");
  const double m = j["samples"].get<double>();
  // T of one data set fluctuates by sqrt(2/(3N)) ~ 2.6 % (N = 1000) plus slow F-refinement
  // error; the mean of M = 12 uncorrelated sets is within 4 std/sqrt(M) of the target, and
  // the refinement leaves at most ~1 % bias (its last T estimate has that error).
  const double t = j["temperature"]["mean"], ts = j["temperature"]["std"];
  EXPECT_NEAR(t, 1.0, 4 * ts / std::sqrt(m) + 0.012);
  // Injected and dissipated power differ only by dK/dt; over the M intervals the sum
  // telescopes to (K_end - K_start) / (N M dt), of std sqrt(2) std(K) / (N M dt).
  const double inj = j["energy_balance"]["injected_rate"],
               dis = j["energy_balance"]["dissipated_rate"];
  const double dt = j["time"]["data_set_interval"];
  const double k_std = 1.5 * t * std::sqrt(2.0 / 3.0 * 1000) / 1000;  // per particle
  EXPECT_NEAR(inj, dis, 4 * std::sqrt(2.0) * k_std / (dt * m));
  EXPECT_LT(j["momentum_max_abs"].get<double>(), 1e-9);
  EXPECT_EQ(j["status"], "ok");
  // The Enskog prediction is only approximate for a dense inelastic gas; within 10 % here.
  EXPECT_NEAR(j["collision_frequency"]["mean"].get<double>(),
              j["collision_frequency"]["enskog"].get<double>(),
              0.1 * j["collision_frequency"]["enskog"].get<double>());
}

nlohmann::json physics_only(nlohmann::json j) {
  j.erase("events");  // wall time and rates differ from run to run; the counts are checked below
  return j;
}

TEST(Run, SameSeedSameSummaryOtherSeedOther) {
  auto sets = testing_util::with_set(kSmall, "run.data_sets=3");
  const nlohmann::json a = run_once(sets, "seed_a");
  const nlohmann::json b = run_once(sets, "seed_b");
  sets.push_back("run.seed=2");
  const nlohmann::json c = run_once(sets, "seed_c");
  EXPECT_EQ(physics_only(a).dump(), physics_only(b).dump());
  EXPECT_EQ(a["events"]["collisions"], b["events"]["collisions"]);
  EXPECT_NE(a["temperature"]["mean"], c["temperature"]["mean"]);
}

// The engine's batch work on 1 or 2 threads: the same summary bit for bit (N = 1000 has 11
// cells a side, so 2 threads really split the re-prediction after every kick).
TEST(Run, SameSummaryForAnyEngineThreadCount) {
  auto sets = testing_util::with_set(kSmall, "run.data_sets=3");
  const nlohmann::json a = run_once(sets, "threads_1", 1);
  const nlohmann::json b = run_once(sets, "threads_2", 2);
  EXPECT_EQ(physics_only(a).dump(), physics_only(b).dump());
  EXPECT_EQ(a["events"]["collisions"], b["events"]["collisions"]);
}

TEST(Run, ElasticUnforcedGasMatchesEnskog) {
  auto sets = kSmall;
  sets.insert(sets.end(), {"system.restitution=1", "forcing.kind=none", "system.n_particles=2000"});
  const nlohmann::json j = run_once(sets, "elastic");
  // Elastic: T is conserved exactly and a2 = 0 (Maxwellian) within its sampling error
  // (4/15 sqrt(45)/sqrt(N M) per set mean).
  EXPECT_NEAR(j["temperature"]["mean"].get<double>(), 1.0, 1e-9);
  const double se = 4.0 / 15.0 * std::sqrt(45.0) / std::sqrt(2000.0 * 12);
  EXPECT_NEAR(j["sonine"]["a2"]["mean"].get<double>(), 0.0, 4 * se);
  const double z = j["pressure"]["mean"], ze = j["pressure"]["enskog"], zs = j["pressure"]["std"];
  EXPECT_NEAR(z, ze, 4 * zs / std::sqrt(12.0) + 0.005 * ze);
}

}  // namespace
}  // namespace grangas
