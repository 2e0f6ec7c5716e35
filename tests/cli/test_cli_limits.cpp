// tests/cli/test_cli_limits.cpp — the plan's limits through the binary: `grangas run`,
// `grangas run --dry-run` and a sweep with one such point all refuse alike (exit 2, one line
// naming the key, nothing written), and --dry-run prints the memory estimate.
#include <algorithm>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "cli/cli_fixture.hpp"

namespace {

using namespace grangas_cli_test;
namespace fs = std::filesystem;

struct Limit {
  std::string set;   // table.key=value
  std::string key;   // what the message must name
  std::string good;  // an allowed value of the same key (the sweep's other point)
};

// Each was accepted by --dry-run (and most by the run or a sweep) on the old code.
const std::vector<Limit> kLimits = {
    {"run.data_set_interval=1e20", "run.data_set_interval in [5, ", "10"},
    {"run.data_sets=1e15", "run.data_sets in [2, ", "4"},
    {"run.equilibration=1e30", "run.equilibration in [0, ", "2"},
    {"forcing.strength=1e300", "forcing.strength = 1e+300 is outside the allowed range [", "1"},
    {"forcing.temperature=1e-300", "forcing.temperature = 1e-300 is outside the allowed range [",
     "1"},
    {"forcing.temperature=1e300", "forcing.temperature = 1e+300 is outside the allowed range [",
     "1"},
    {"system.volume_fraction=1e-300", "system.volume_fraction = 1e-300 is outside the allowed",
     "0.2"},
    {"forcing.kind=none", "forcing.kind = \"none\" with system.restitution = 0.5 < 1",
     "\"white_noise\""},
};

void expect_refusal(const Result& r, const std::string& needle) {
  EXPECT_EQ(r.code, 2) << needle << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST_F(Cli, PlanLimitsAreRefusedByRunAndDryRunAlike) {
  for (const Limit& l : kLimits) {
    expect_refusal(run({"run", "--dry-run", "--set", l.set}), l.key);
    const fs::path out = dir_ / "out";
    expect_refusal(run({"run", "-q", "--out", out.string(), "--set", l.set}), l.key);
    EXPECT_FALSE(fs::exists(out)) << l.set << " wrote " << out;
  }
}

TEST_F(Cli, ASweepWithOnePointBeyondTheLimitsRunsNothing) {
  for (const Limit& l : kLimits) {
    const size_t eq = l.set.find('=');
    const std::string key = l.set.substr(0, eq), bad = l.set.substr(eq + 1);
    write(dir_ / "sweep.toml",
          "[base.system]\nn_particles = 200\n[base.run]\ndata_sets = 4\n"
          "equilibration = 2\n[grid]\n\"" +
              key + "\" = [" + l.good + ", " + (key == "forcing.kind" ? "\"none\"" : bad) + "]\n");
    const fs::path out = dir_ / "sweep";
    const Result r = run({"sweep", (dir_ / "sweep.toml").string(), "--out", out.string(), "-q"});
    expect_refusal(r, "sweep point '");
    EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << l.set << ": the sweep wrote " << out;
  }
}

// The size of "about <x> <unit>" in bytes.
double about_bytes(const std::string& text) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(R"(about ([0-9.]+) (B|kB|MB|GB|TB|PB|EB))")))
    return -1;
  const std::vector<std::string> u = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  const auto k = std::find(u.begin(), u.end(), m[2].str()) - u.begin();
  return std::stod(m[1]) * std::pow(1000.0, double(k));
}

TEST_F(Cli, DryRunPrintsTheMemoryAndARunThatCannotFitIsRefused) {
  const Result ok = run({"run", "--dry-run"});
  ASSERT_EQ(ok.code, 0) << ok.err;
  // N = 4000 at the defaults: 4000 x ~230 bytes, a 54^3-point grid (0.65 MB), 32 MiB fixed.
  const double m = about_bytes(ok.err);  // on stderr: stdout is the resolved config
  EXPECT_GT(m, 30e6) << ok.err;
  EXPECT_LT(m, 60e6) << ok.err;
  EXPECT_NE(ok.err.find("this machine has"), std::string::npos) << ok.err;
  EXPECT_EQ(ok.out.find("memory"), std::string::npos) << ok.out;
  // L = 806 at spacing 0.05: G^3 ~ 4e12 points of 4 bytes (the old code failed only after
  // allocating the engine, 90 s in, for a grid of 8e10 points).
  const fs::path out = dir_ / "out";
  const std::vector<std::string> big = {"--set", "system.n_particles=10000000",
                                        "--set", "system.volume_fraction=0.01",
                                        "--set", "measure.fft_spacing=0.05"};
  std::vector<std::string> args = {"run", "-q", "--out", out.string()};
  args.insert(args.end(), big.begin(), big.end());
  const Result r = run(args);
  expect_refusal(r, "the run needs about");
  EXPECT_NE(r.err.find("this machine has"), std::string::npos) << r.err;
  EXPECT_GT(about_bytes(r.err), 1e13) << r.err;
  EXPECT_FALSE(fs::exists(out));
  args = {"run", "--dry-run"};
  args.insert(args.end(), big.begin(), big.end());
  expect_refusal(run(args), "the run needs about");
}

}  // namespace
