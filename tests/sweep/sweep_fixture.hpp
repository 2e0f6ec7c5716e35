// sweep/sweep_fixture.hpp — the fixture of the sweep tests that run the grangas binary: a fresh
// directory of the test's own holding sweep.toml, the `grangas sweep` command line, and the
// same command under `mpirun -np K`.
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "checkpoint/process_util.hpp"

namespace grangas::testing_util {

inline bool have_mpirun() {
  return std::system("command -v mpirun >/dev/null 2>&1") == 0;
}

// `args` under `mpirun -np np` (as root and on a machine with fewer cores than ranks, as CI).
inline std::vector<std::string> under_mpirun(const std::vector<std::string>& args, int np = 2) {
  std::string cmd =
      "exec mpirun -np " + std::to_string(np) + " --oversubscribe --allow-run-as-root";
  for (const std::string& a : args) cmd += " '" + a + "'";
  return {"/bin/sh", "-c", cmd};
}

// dir_ = fresh_dir(<suite>_<test>), created, with spec_ = dir_/sweep.toml holding `spec`; the
// directory stays when the test failed.
class SweepFixture : public ::testing::Test {
 protected:
  explicit SweepFixture(const char* spec) : spec_text_(spec) {}
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fresh_dir(std::string(info->test_suite_name()) + "_" + info->name());
    std::filesystem::create_directories(dir_);
    spec_ = dir_ / "sweep.toml";
    std::ofstream(spec_) << spec_text_;
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }
  std::vector<std::string> sweep_args(const std::filesystem::path& out) const {
    return {GRANGAS_EXE, "sweep", spec_.string(), "--out", out.string(), "--quiet"};
  }
  const char* spec_text_;
  std::filesystem::path dir_, spec_;
};

}  // namespace grangas::testing_util
