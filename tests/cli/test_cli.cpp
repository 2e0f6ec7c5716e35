// Runs the built `grangas` binary: bad input exits 2 with one stderr line naming the key,
// and nothing already in --out is touched.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_fixture.hpp"
#include "io/build_info.hpp"
#include "io/config.hpp"

namespace {

using namespace grangas_cli_test;
namespace fs = std::filesystem;

// The bad inputs of the brief, each with the key its message must name.
const std::vector<std::pair<std::string, std::string>> kBadSets = {
    {"system.restitution=1.5", "system.restitution"},
    {"system.restitutoin=0.5", "system.restitutoin"},
    {"system.volume_fraction=0.8", "system.volume_fraction"},
    {"system.n_particles=-5", "system.n_particles"},
    {"system.restitution=high", "system.restitution"},
    {"run.data_set_interval=3", "run.data_set_interval"},
    {"run.data_sets=1", "run.data_sets"},
    {"forcing.kick_interval=0", "forcing.kick_interval"},
    {"forcing.kick_interval=0.5", "forcing.kick_interval"},
    {"forcing.temperature=0", "forcing.temperature"},
    {"forcing.strength=-1", "forcing.strength"},
    {"forcing.kind=sinusoidal", "forcing.kind"},
    {"forcing.kicked=3", "forcing.kicked"},
    {"measure.sonine_order=1", "measure.sonine_order"},
    {"measure.sonine_order=13", "measure.sonine_order"},
    {"measure.tail_window=[4,2]", "measure.tail_window"},
    {"measure.power_law_window=[5]", "measure.power_law_window"},
};

void expect_one_line_error(const Result& r, const std::string& key) {
  EXPECT_EQ(r.code, 2) << key << ": " << r.err;
  EXPECT_EQ(r.err.rfind("grangas: error: ", 0), 0u) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
  EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
}

TEST_F(Cli, BadOverridesExitTwoAndTouchNothing) {
  const fs::path out = dir_ / "run";
  fs::create_directories(out);
  write(out / "keep.txt", "precious\n");
  for (const auto& [set, key] : kBadSets) {
    const Result r = run({"run", "--out", out.string(), "--set", set, "--quiet"});
    expect_one_line_error(r, key);
  }
  EXPECT_EQ(slurp(out / "keep.txt"), "precious\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(out), {}), 1);
}

TEST_F(Cli, BadConfigFilesExitTwo) {
  write(dir_ / "syntax.toml", "[system]\nrestitution = = 0.5\n");
  expect_one_line_error(run({"run", (dir_ / "syntax.toml").string()}), "line 2");
  write(dir_ / "type.toml", "[run]\ndata_sets = \"many\"\n");
  expect_one_line_error(run({"run", (dir_ / "type.toml").string()}), "run.data_sets");
  write(dir_ / "trio.toml", "[system]\nn_particles=10\nvolume_fraction=0.1\nbox_length=30\n");
  expect_one_line_error(run({"run", (dir_ / "trio.toml").string()}), "system.box_length");
  expect_one_line_error(run({"run", (dir_ / "missing.toml").string()}), "missing.toml");
}

TEST_F(Cli, BadCommandLinesExitTwo) {
  expect_one_line_error(run({"run", "--no-such-option"}), "--no-such-option");
  expect_one_line_error(run({"run", "--set", "restitution=0.5"}), "--set");
  expect_one_line_error(run({}), "subcommand");
  expect_one_line_error(run({"frobnicate"}), "frobnicate");
}

// Error lines quote at most ~80 characters of an offending argument (io/error_text.hpp).
TEST_F(Cli, LongArgumentsAreQuotedCut) {
  const std::string x(10000, 'x');
  for (const std::vector<std::string>& args : {std::vector<std::string>{"run", "--" + x},
                                               {"run", "--no-such=" + x},
                                               {x},
                                               {"run", "--set", x},
                                               {"run", "--set", "forcing.kind=" + x},
                                               {"run", x + ".toml"},
                                               {"theory", "--restitution", x}}) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << r.err.substr(0, 300);
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err.substr(0, 300);
    EXPECT_EQ(r.err.find(std::string(81, 'x')), std::string::npos) << r.err.size();
    EXPECT_NE(r.err.find("xxx...xxx"), std::string::npos) << r.err.substr(0, 300);
  }
}

TEST_F(Cli, RefusesAnOutDirThatHoldsARun) {
  const fs::path out = dir_ / "old";
  fs::create_directories(out);
  write(out / "config.toml", "# an earlier run\n");
  expect_one_line_error(run({"run", "--out", out.string(), "--quiet"}), "config.toml");
  EXPECT_EQ(slurp(out / "config.toml"), "# an earlier run\n");
  write(dir_ / "file", "x");
  expect_one_line_error(run({"run", "--out", (dir_ / "file").string()}), "not a directory");
  EXPECT_EQ(slurp(dir_ / "file"), "x");
}

TEST_F(Cli, DryRunPrintsAConfigThatParsesBack) {
  // Without forcing the steady protocol needs an elastic gas (the run's own validation).
  const std::vector<std::string> sets = {"system.n_particles=1001", "forcing.kind=none",
                                         "system.restitution=1"};
  const Result r = run({"run", "--dry-run", "--set", sets[0], "-s", sets[1], "-s", sets[2]});
  ASSERT_EQ(r.code, 0) << r.err;
  const grangas::Config c = grangas::parse_config(r.out);
  EXPECT_EQ(c.system.n_particles, 1001);
  EXPECT_EQ(c.forcing.kicked, 1000);
  EXPECT_EQ(c.forcing.kind, "none");
  EXPECT_TRUE(c == grangas::parse_config("", sets));
  EXPECT_TRUE(fs::is_empty(dir_));  // wrote nothing
}

TEST_F(Cli, SetDoesNotSwallowThePositionalConfig) {
  write(dir_ / "c.toml", "[system]\nrestitution = 0.75\n");
  const Result r = run({"run", "--set", "run.seed=5", (dir_ / "c.toml").string(), "--dry-run"});
  ASSERT_EQ(r.code, 0) << r.err;
  const grangas::Config c = grangas::parse_config(r.out);
  EXPECT_DOUBLE_EQ(c.system.restitution, 0.75);
  EXPECT_EQ(c.run.seed, 5u);
}

TEST_F(Cli, HelpAndVersion) {
  const Result v = run({"--version"});
  EXPECT_EQ(v.code, 0);
  // The version of CMakeLists.txt, with the build's commit, compiler and type (io/build_info).
  const grangas::BuildInfo& b = grangas::build_info();
  EXPECT_STREQ(b.version, GRANGAS_PROJECT_VERSION);
  EXPECT_EQ(v.out, std::string("grangas ") + GRANGAS_PROJECT_VERSION + " (commit " + b.commit +
                       ", " + b.compiler + ", " + b.build_type + ")\n");
  const Result h = run({"--help"});
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("run"), std::string::npos);
  EXPECT_NE(h.out.find("theory"), std::string::npos);
  const Result rh = run({"run", "--help"});
  EXPECT_EQ(rh.code, 0);
  EXPECT_NE(rh.out.find("--set"), std::string::npos);
  EXPECT_NE(rh.out.find("--out"), std::string::npos);
}

TEST_F(Cli, TheoryJsonHasTheKeyNumbers) {
  const Result r = run({"theory", "--restitution", "0.8", "--volume-fraction", "0.1", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"a2_hs", "a2_mm", "chi", "collision_frequency", "pressure", "cooling_rate"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(j[key].is_number()) << key;
  }
  const Result f = run({"theory", "-e", "0.8", "-n", "0.1", "--strength", "0.2", "--json"});
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_TRUE(nlohmann::json::parse(f.out).contains("temperature"));
  const Result text = run({"theory", "-e", "0.8", "-n", "0.1"});
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("a2_hs"), std::string::npos);
}

// A mixture (docs/mixtures.md): the temperature ratios of tests/theory's hand-checked case
// (equal sizes, mass ratio 4, e = 0.8, nu = 0.1); the heated F round trip through -F.
TEST_F(Cli, TheoryMixtureGivesTheTemperatureRatios) {
  const Result r = run({"theory", "-e", "0.8", "-n", "0.1", "--species", "1:1:0.5", "--species",
                        "1:4:0.5", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["cooling"]["temperature_ratio"][1].get<double>(), 1.1457258212373282, 1e-9);
  EXPECT_NEAR(j["heated"]["temperature_ratio"][0].get<double>(), 1.0332923287424725, 1e-9);
  std::ostringstream f;
  f.precision(17);
  f << j["heated"]["noise_strength"].get<double>();
  const Result back = run({"theory", "-e", "0.8", "-n", "0.1", "--species", "1:1:0.5", "--species",
                           "1:4:0.5", "-F", f.str(), "--json"});
  ASSERT_EQ(back.code, 0) << back.err;
  EXPECT_NEAR(nlohmann::json::parse(back.out)["temperature"].get<double>(), 1.0, 1e-12);
  const Result text = run({"theory", "-e", "0.8", "-n", "0.1", "--species", "1:1:0.5", "--species",
                           "1:4:0.5", "--pair", "0:1:0.9"});
  EXPECT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("T_s/T cooling"), std::string::npos);
  expect_one_line_error(run({"theory", "-e", "0.8", "-n", "0.1", "--species", "1:4"}), "--species");
  expect_one_line_error(
      run({"theory", "-e", "0.8", "-n", "0.1", "--species", "1:1:0.5", "--species", "1:4:0.6"}),
      "fractions");
  expect_one_line_error(
      run({"theory", "-e", "0.8", "-n", "0.1", "--species", "1:1:1", "--pair", "0:3:0.5"}),
      "--pair");
}

TEST_F(Cli, TheoryBadInputExitsTwo) {
  expect_one_line_error(run({"theory", "-e", "1.5", "-n", "0.1"}), "restitution");
  expect_one_line_error(run({"theory", "-e", "0.5"}), "--volume-fraction");
  expect_one_line_error(run({"theory", "-e", "0.5", "-n", "0.1", "-T", "1", "-F", "1"}),
                        "--strength");
}

}  // namespace
