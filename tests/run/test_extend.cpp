// tests/run/test_extend.cpp — extending a finished run (`--resume DIR --set run.data_sets=M`,
// run/extend.hpp): the result equals bit for bit the run that asked for M from the start, with
// replicas (the data sets are re-split over them as that run splits them), and keys that would
// change the past are refused by name before anything is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.hpp"
#include "io/config.hpp"
#include "io/initial_state_file.hpp"
#include "run/run.hpp"
#include "util/test_util.hpp"  // fresh_dir: a directory of this process

namespace grangas {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kBase = {"system.n_particles=300",     "system.restitution=0.7",
                                        "run.data_set_interval=5",    "run.equilibration=10",
                                        "measure.correlations=false", "run.replicas=2"};

fs::path dir_of(const std::string& name) {
  return testing_util::fresh_dir("test_extend_" + name);
}

RunOptions quiet(const fs::path& d) {
  RunOptions o;
  o.out_dir = d.string();
  o.quiet = true;
  o.threads = 1;
  return o;
}

nlohmann::json physics(const fs::path& d) {
  std::ifstream in(d / "summary.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j.erase("events");  // wall time and rates
  return j;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Extend, EqualsTheRunThatAskedForMFromTheStart) {
  auto sets4 = kBase, sets7 = kBase;
  sets4.push_back("run.data_sets=4");
  sets7.push_back("run.data_sets=7");
  const fs::path a = dir_of("a"), b = dir_of("b");
  ASSERT_EQ(run_simulation(parse_config("", sets4), quiet(a)), 0);
  ASSERT_EQ(extend_simulation(quiet(a), {"run.data_sets=7"}), 0);
  ASSERT_EQ(run_simulation(parse_config("", sets7), quiet(b)), 0);
  EXPECT_EQ(physics(a).dump(), physics(b).dump());
  EXPECT_EQ(physics(a)["samples"].get<int>(), 7);
  EXPECT_EQ(slurp(a / "config.toml"), slurp(b / "config.toml"));
  // Replica 0 went from 2 to 4 data sets, replica 1 from 2 to 3: both final states agree.
  for (const char* r : {"replica-0", "replica-1"}) {
    const InitialState sa = read_initial_state((a / r / "final.h5").string());
    const InitialState sb = read_initial_state((b / r / "final.h5").string());
    ASSERT_EQ(sa.pos.size(), sb.pos.size());
    for (size_t i = 0; i < sa.pos.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(sa.pos[i][k], sb.pos[i][k]) << r;
        ASSERT_EQ(sa.vel[i][k], sb.vel[i][k]) << r;
      }
  }
}

TEST(Extend, RefusesKeysThatChangeThePast) {
  auto sets = kBase;
  sets.push_back("run.data_sets=2");
  const fs::path a = dir_of("refuse");
  ASSERT_EQ(run_simulation(parse_config("", sets), quiet(a)), 0);
  const std::string before = slurp(a / "config.toml");
  auto refused = [&](const std::vector<std::string>& over, const std::string& key) {
    try {
      extend_simulation(quiet(a), over);
      ADD_FAILURE() << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(a / "config.toml"), before);
  };
  refused({"run.data_sets=4", "system.restitution=0.5"}, "system.restitution cannot be changed");
  refused({"run.seed=5"}, "run.seed cannot be changed");
  refused({"run.data_sets=1"}, "run.data_sets");
  // Allowed: the output intervals (and nothing else changes).
  EXPECT_EQ(extend_simulation(quiet(a), {"output.progress_seconds=9"}), 0);
}

}  // namespace
}  // namespace grangas
