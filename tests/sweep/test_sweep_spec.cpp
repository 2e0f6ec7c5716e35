// The sweep file: the grid's product in file order (first key slowest), point names, the
// base config carried to every point exactly, and bad input as one-line InputErrors; the
// table leaves wall-clock fields out.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "sweep/sweep_spec.hpp"
#include "sweep/sweep_table.hpp"

namespace grangas {
namespace {

const char* kSweep = R"(
[base.system]
n_particles = 2000
volume_fraction = 0.1
[base.run]
data_sets = 7
[grid]
"system.restitution" = [0.3, 0.8]
"run.seed" = [1, 2, 3]
)";

TEST(SweepSpec, ProductInFileOrderWithNames) {
  const SweepSpec s = parse_sweep(kSweep);
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.keys, (std::vector<std::string>{"system.restitution", "run.seed"}));
  EXPECT_EQ(s.points[0].name, "restitution=0.3_seed=1");
  EXPECT_EQ(s.points[1].name, "restitution=0.3_seed=2");
  EXPECT_EQ(s.points[5].name, "restitution=0.8_seed=3");
  EXPECT_EQ(s.points[4].config.system.restitution, 0.8);
  EXPECT_EQ(s.points[4].config.run.seed, 2u);
  EXPECT_EQ(s.points[4].config.system.n_particles, 2000);
  EXPECT_EQ(s.points[4].config.system.volume_fraction, 0.1);
  EXPECT_EQ(s.points[4].config.run.data_sets, 7);
  EXPECT_DOUBLE_EQ(s.points[0].cost, 2000.0 * (50 + 7 * 10));
}

TEST(SweepSpec, NestedGridTablesAndNameClashes) {
  const SweepSpec s = parse_sweep(R"(
[grid.measure]
threads = [1, 2]
[grid.run]
replicas = [1]
data_sets = [4]
)");
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[1].name, "threads=2_replicas=1_data_sets=4");
  const SweepSpec t = parse_sweep(R"(
[grid]
"measure.threads" = [1]
"dsmc.threads" = [2]
)");
  EXPECT_EQ(t.points[0].name, "measure.threads=1_dsmc.threads=2");
  EXPECT_EQ(parse_sweep("").points.at(0).name, "base");
  EXPECT_EQ(parse_sweep("[grid]\n\"measure.tail_window\" = [[2.5, 4.0]]\n").points[0].name,
            "tail_window=2.5,4");
}

void expect_error(const std::string& text, const std::string& part) {
  try {
    parse_sweep(text);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(part), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(SweepSpec, BadInputNamesTheKeyOrThePoint) {
  expect_error("[grid]\n\"system.restitution\" = [0.5, 1.5]\n",
               "sweep point 'restitution=1.5': system.restitution = 1.5");
  expect_error("[grid]\n\"system.restitutoin\" = [0.5]\n", "unknown key 'system.restitutoin'");
  expect_error("[base.system]\nrestitution = 2\n", "system.restitution");
  expect_error("[grid]\n\"system.restitution\" = 0.5\n", "non-empty list");
  expect_error("[grid]\n\"system.restitution\" = []\n", "non-empty list");
  expect_error("[grid]\nrestitution = [0.5]\n", "\"table.key\"");
  expect_error("[other]\n", "unknown table 'other'");
  expect_error("[base]\nsystem = 3\n", "base.system must be a table");
  expect_error("[grid\n", "TOML syntax error");
  expect_error("[grid]\n\"run.seed\" = [1, 1]\n", "both named 'seed=1'");
  std::string big = "[grid]\n";
  for (const char* key : {"run.seed", "run.data_sets", "system.n_particles", "forcing.temperature",
                          "run.equilibration", "measure.threads"}) {
    big += fmt::format("\"{}\" = [", key);
    for (int v = 2; v < 8; ++v) big += fmt::format("{}{}", v > 2 ? ", " : "", v * 10);
    big += "]\n";
  }
  expect_error(big, "more than 10000 points");  // 6^6 points, refused before any is parsed
}

// MD points get the run's plan checks up front (a run that cannot be steady, an engine too
// dilute); a DSMC point is not an engine run and keeps grangas dsmc's own checks.
TEST(SweepSpec, MdPointsGetTheRunsPlanChecksDsmcPointsDoNot) {
  expect_error("[grid]\n\"forcing.kind\" = [\"white_noise\", \"none\"]\n",
               "sweep point 'kind=none': forcing.kind = \"none\" with system.restitution");
  expect_error("[grid]\n\"run.data_sets\" = [4, 1e15]\n",
               "sweep point 'data_sets=1000000000000000': run.equilibration + run.data_sets");
  const char* dilute = "[base.system]\nvolume_fraction = 1e-8\n[grid]\nmethod = [\"dsmc\"]\n";
  EXPECT_NO_THROW(parse_sweep(dilute));
  expect_error("[base.system]\nvolume_fraction = 1e-8\n[grid]\nmethod = [\"md\"]\n",
               "system.volume_fraction = 1e-08 is outside the allowed range [1e-07, 0.49]");
}

TEST(SweepSpec, BadMethodsAndPoints) {
  expect_error("[grid]\nmethod = [\"md\", \"mc\"]\n",
               "grid.\"method\" = \"mc\" must be \"md\" or \"dsmc\"");
  expect_error("[points.a]\nmethod = 1\n",
               "points.\"a\".\"method\" = 1 must be \"md\" or \"dsmc\"");
  expect_error("[grid]\n\"run.seed\" = [1]\n[points.a]\n\"run.seed\" = 1\n",
               "both a [grid] and [points]");
  expect_error("[points]\na = 1\n", "points.\"a\" must be a table");
  expect_error("[points.\"a/b\"]\n", "point name 'a/b' must be a directory name");
  expect_error("[points.\"..\"]\n", "point name '..'");
  expect_error("[points.a]\nrestitution = 0.5\n",
               "points.\"a\" key \"restitution\" must have the form");
  expect_error("[points.a]\n\"system.restitution\" = 1.5\n",
               "sweep point 'a': system.restitution = 1.5");
}

TEST(SweepSpec, MethodAxis) {
  const SweepSpec s =
      parse_sweep("[grid]\n\"system.restitution\" = [0.3, 0.8]\nmethod = [\"md\", \"dsmc\"]\n");
  ASSERT_EQ(s.points.size(), 4u);
  EXPECT_EQ(s.keys, (std::vector<std::string>{"system.restitution", "method"}));
  EXPECT_EQ(s.points[1].name, "restitution=0.3_method=dsmc");
  EXPECT_EQ(s.points[0].method, Method::md);
  EXPECT_EQ(s.points[1].method, Method::dsmc);
  EXPECT_EQ(s.points[3].method, Method::dsmc);
  EXPECT_EQ(s.points[3].config.system.restitution, 0.8);
  EXPECT_EQ(s.points[1].values, (std::vector<std::string>{"0.3", "\"dsmc\""}));
  EXPECT_EQ(parse_sweep("[grid]\n\"run.seed\" = [1]\n").points[0].method, Method::md);
}

// Listed points: a set that is no product, in file order, each with its own values.
TEST(SweepSpec, ListedPointsInFileOrder) {
  const SweepSpec s = parse_sweep(R"(
[base.run]
data_sets = 7
[points."e0.1_5nu0"]
"system.restitution" = 0.1
"run.seed" = 1
[points."e0.1_1nu0".system]
restitution = 0.1
volume_fraction = 0.0428
[points."dsmc_e0.1_5nu0"]
method = "dsmc"
"system.restitution" = 0.1
)");
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.points[0].name, "e0.1_5nu0");
  EXPECT_EQ(s.points[1].name, "e0.1_1nu0");
  EXPECT_EQ(s.points[2].name, "dsmc_e0.1_5nu0");
  EXPECT_EQ(s.keys, (std::vector<std::string>{"system.restitution", "run.seed",
                                              "system.volume_fraction", "method"}));
  EXPECT_EQ(s.points[0].values, (std::vector<std::string>{"0.1", "1", "", "\"md\""}));
  EXPECT_EQ(s.points[1].values, (std::vector<std::string>{"0.1", "", "0.0428", "\"md\""}));
  EXPECT_EQ(s.points[2].values, (std::vector<std::string>{"0.1", "", "", "\"dsmc\""}));
  EXPECT_EQ(s.points[0].config.run.seed, 1u);
  EXPECT_EQ(s.points[1].config.system.volume_fraction, 0.0428);
  EXPECT_EQ(s.points[1].config.run.data_sets, 7);
  EXPECT_EQ(s.points[2].method, Method::dsmc);
  EXPECT_EQ(s.points[0].method, Method::md);
}

TEST(SweepTable, FlattensNumbersAndDropsWallClock) {
  const nlohmann::json summary = {
      {"temperature", {{"mean", 1.5}, {"std", 0.1}}},
      {"sonine", {{"a2", {{"mean", 0.01}}}}},
      {"events", {{"wall_seconds", 3.0}, {"events_per_second", 9.0}, {"collisions", 100}}},
      {"status", "ok"}};
  const auto m = summary_numbers(summary);
  EXPECT_EQ(m.at("temperature.mean"), 1.5);
  EXPECT_EQ(m.at("sonine.a2.mean"), 0.01);
  EXPECT_EQ(m.at("events.collisions"), 100);
  EXPECT_FALSE(m.count("events.wall_seconds"));
  EXPECT_FALSE(m.count("events.events_per_second"));
  const SweepSpec s = parse_sweep("[grid]\n\"run.seed\" = [1, 2]\n");
  std::vector<PointOutcome> rows(2);
  rows[0].status = "ok";
  rows[0].summary = summary;
  rows[1].status = "failed";
  rows[1].exit_code = 3;
  rows[1].error = "collapse, at t = 1";
  const std::string csv = sweep_csv(s, rows);
  EXPECT_NE(csv.find("point,run.seed,status,exit_code,error,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("seed=2,2,failed,3,\"collapse, at t = 1\""), std::string::npos) << csv;
}

// Error lines quote at most ~80 characters of an offending value (io/error_text.hpp).
TEST(SweepSpec, LongOffendingValuesAreQuotedCut) {
  const std::string x(10000, 'x');
  for (const std::string& text :
       {"[grid]\n\"" + x + "\" = [1]\n", "[grid]\n\"system." + x + "\" = [1, 2]\n", "[" + x + "]\n",
        "[grid]\n\"forcing.kind\" = [\"" + x + "\"]\n", "[base]\n" + x + " = 1\n"}) {
    try {
      parse_sweep(text);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.find('\n'), std::string::npos);
      EXPECT_EQ(msg.find(std::string(81, 'x')), std::string::npos) << msg.size();
      EXPECT_NE(msg.find("xxx...xxx"), std::string::npos) << msg.substr(0, 300);
    }
  }
}

}  // namespace
}  // namespace grangas
