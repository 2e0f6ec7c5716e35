// The method axis of a sweep: a point of method "dsmc" runs the DSMC solver and leaves the
// files of `grangas dsmc` (the same results.h5 datasets, byte for byte), beside MD points; the
// table is the same in turn, with -j 2, under `mpirun -np 2` and from the Slurm array's tasks.
#include <gtest/gtest.h>

#include <cstdlib>

#include "sweep/sweep_fixture.hpp"

namespace grangas {
namespace {

using namespace testing_util;

// Two listed points (no product): an MD point and a DSMC point of another e.
const char* kSweep = R"(
[base.system]
n_particles = 300
[base.run]
equilibration = 10
data_sets = 4
data_set_interval = 5
[base.measure]
correlations = false
[points."md_e0.4"]
"system.restitution" = 0.4
[points."dsmc_e0.8"]
method = "dsmc"
"system.restitution" = 0.8
"run.seed" = 3
)";

class SweepMethod : public SweepFixture {
 protected:
  SweepMethod() : SweepFixture(kSweep) {}
};

TEST_F(SweepMethod, DsmcPointsRunTheDsmcSolverWhereverTheSweepRuns) {
  const fs::path serial = dir_ / "serial";
  ASSERT_EQ(run(sweep_args(serial), dir_ / "serial.log"), 0) << slurp(dir_ / "serial.log");
  const nlohmann::json dsmc = nlohmann::json::parse(slurp(serial / "dsmc_e0.8" / "summary.json"));
  EXPECT_EQ(dsmc.value("method", ""), "dsmc");
  EXPECT_EQ(dsmc.value("restitution", 0.0), 0.8);
  const nlohmann::json md = nlohmann::json::parse(slurp(serial / "md_e0.4" / "summary.json"));
  EXPECT_NE(md.value("method", "md"), "dsmc");
  EXPECT_TRUE(fs::exists(serial / "md_e0.4" / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(serial / "dsmc_e0.8" / "checkpoint.bin"));
  // The point is `grangas dsmc` of its config.toml: the same datasets, byte for byte.
  const fs::path ref = dir_ / "ref";
  ASSERT_EQ(run({GRANGAS_EXE, "dsmc", (serial / "dsmc_e0.8" / "config.toml").string(), "--out",
                 ref.string(), "-q"},
                dir_ / "ref.log"),
            0)
      << slurp(dir_ / "ref.log");
  const auto want = h5_datasets(ref / "results.h5");
  ASSERT_FALSE(want.empty());
  EXPECT_EQ(h5_datasets(serial / "dsmc_e0.8" / "results.h5"), want);
  // The table's method column (a key of the listed points), MD spelled out where unset.
  const std::string csv = slurp(serial / "sweep.csv");
  EXPECT_EQ(csv.rfind("point,system.restitution,method,run.seed,status,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\nmd_e0.4,0.4,\"\"\"md\"\"\",,ok,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ndsmc_e0.8,0.8,\"\"\"dsmc\"\"\",3,ok,0,"), std::string::npos) << csv;

  // -j 2: both points at once, the same table.
  std::vector<std::string> j2 = sweep_args(dir_ / "jobs");
  j2.insert(j2.end(), {"-j", "2"});
  ASSERT_EQ(run(j2, dir_ / "jobs.log"), 0) << slurp(dir_ / "jobs.log");
  EXPECT_EQ(slurp(dir_ / "jobs" / "sweep.csv"), csv);

  // The Slurm array: each task runs its point's own command; the sweep then collects.
  const fs::path slurm = dir_ / "slurm";
  ASSERT_EQ(run({GRANGAS_EXE, "sweep", "--slurm", spec_.string(), "--out", slurm.string()},
                dir_ / "slurm.log"),
            0)
      << slurp(dir_ / "slurm.log");
  for (int task : {0, 1})
    ASSERT_EQ(run({"/bin/sh", "-c",
                   "SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " exec bash '" +
                       (slurm / "sweep.slurm").string() + "'"},
                  dir_ / "task.log"),
              0)
        << slurp(dir_ / "task.log");
  EXPECT_EQ(nlohmann::json::parse(slurp(slurm / "dsmc_e0.8" / "summary.json")).value("method", ""),
            "dsmc");
  ASSERT_EQ(run(sweep_args(slurm), dir_ / "collect.log"), 0) << slurp(dir_ / "collect.log");
  EXPECT_EQ(slurp(slurm / "sweep.csv"), csv);

  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  ASSERT_EQ(run(under_mpirun(sweep_args(dir_ / "mpi")), dir_ / "mpi.log"), 0)
      << slurp(dir_ / "mpi.log");
  EXPECT_EQ(slurp(dir_ / "mpi" / "sweep.csv"), csv);
  EXPECT_EQ(h5_datasets(dir_ / "mpi" / "dsmc_e0.8" / "results.h5"), want);
}

}  // namespace
}  // namespace grangas
