// util/test_util.hpp — the fixture helpers shared by the tests: a fresh directory of the test's
// own (unique to this process), the same with a run.toml in it (process-level tests), a JSON
// file read back, and an in-process run from config overrides returning one of its JSON outputs.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "run/run.hpp"

namespace grangas::testing_util {

// TempDir()/grangas_NAME_PID, removed if it exists (not created). The PID keeps builds that run
// the same test at the same time (worktrees, the sanitized and the release build) apart; the
// same NAME gives the same directory for the whole process.
// `sets` with "KEY=VALUE" in place of the entry of the same KEY (appended if there is none):
// overrides by key name, so a test does not depend on the order of a shared list.
inline std::vector<std::string> with_set(std::vector<std::string> sets,
                                         const std::string& assignment) {
  const std::string key = assignment.substr(0, assignment.find('=') + 1);
  for (std::string& s : sets)
    if (s.compare(0, key.size(), key) == 0) return s = assignment, sets;
  sets.push_back(assignment);
  return sets;
}

inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(::testing::TempDir()) /
                                  ("grangas_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

// fresh_dir(PREFIX_<test name>), created, holding run.toml = `config`; returns the path of
// run.toml (its parent is the directory). The fixture of the process-level tests.
inline std::filesystem::path fresh_run_dir(const std::string& prefix, const std::string& config) {
  const std::filesystem::path dir =
      fresh_dir(prefix + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "run.toml") << config;
  return dir / "run.toml";
}

inline nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// grangas run in-process (quiet) of the config overrides `sets` into `dir`; expects exit code
// `want_exit` and returns DIR/`output` (summary.json of a steady run, cooling.json of a cooling
// run).
inline nlohmann::json run_json(const std::vector<std::string>& sets,
                               const std::filesystem::path& dir, const std::string& output,
                               int want_exit = 0) {
  RunOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  EXPECT_EQ(run_simulation(parse_config("", sets), o), want_exit);
  EXPECT_TRUE(std::filesystem::exists(dir / output)) << (dir / output).string();
  return read_json(dir / output);
}

}  // namespace grangas::testing_util
