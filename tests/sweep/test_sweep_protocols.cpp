// Every protocol on every path of the grangas binary: a sweep of free-cooling points (R = 2
// replicas each) run serially, with -j 2, under `mpirun -np 2` and as Slurm tasks collected by
// the sweep succeeds with cooling.json and summary.json per point and the same table; a cooling
// run through mpirun equals the serial one bit for bit; a rerun of a sweep retries a point that
// failed.
#include <gtest/gtest.h>

#include <cstdlib>

#include "sweep/sweep_fixture.hpp"

namespace grangas {
namespace {

using namespace testing_util;

// Dilute boxes below L_c (L = 23.6): a fraction of a second per point.
const char* kCoolingSweep = R"(
[base.system]
n_particles = 500
volume_fraction = 0.02
[base.forcing]
kind = "none"
[base.run]
protocol = "cooling"
equilibration = 10
cooling_collisions = 10
cooling_samples = 8
replicas = 2
[base.output]
checkpoint_seconds = 0.001
[grid]
"system.restitution" = [0.5, 0.7]
)";
const char* kPoints[] = {"restitution=0.5", "restitution=0.7"};

class SweepProtocols : public SweepFixture {
 protected:
  SweepProtocols() : SweepFixture(kCoolingSweep) {}
  // Every point ok, with its cooling outputs; returns the table.
  std::string expect_cooling_points(const fs::path& out) {
    const std::string csv = slurp(out / "sweep.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
    EXPECT_EQ(csv.find("failed"), std::string::npos) << csv;
    EXPECT_EQ(csv.find("pending"), std::string::npos) << csv;
    EXPECT_NE(csv.find("analysis.a2_scaling"), std::string::npos) << csv;
    for (const char* p : kPoints) {
      for (const char* f :
           {"cooling.json", "summary.json", "replica-1/cooling.json", "replica-1/final.h5"})
        EXPECT_TRUE(fs::exists(out / p / f)) << p << "/" << f;
      EXPECT_FALSE(fs::exists(out / p / "results.h5")) << p << ": the steady loop ran";
      EXPECT_EQ(read_json(out / p / "summary.json")["status"], "ok") << p;
    }
    return csv;
  }
};

TEST_F(SweepProtocols, CoolingPointsSucceedOnEveryPathWithTheSameOutputs) {
  const fs::path serial = dir_ / "serial", jobs = dir_ / "jobs", ranks = dir_ / "mpi";
  ASSERT_EQ(run(sweep_args(serial), dir_ / "serial.log"), 0) << slurp(dir_ / "serial.log");
  const std::string csv = expect_cooling_points(serial);
  std::vector<std::string> j2 = sweep_args(jobs);
  j2.insert(j2.end(), {"-j", "2"});
  ASSERT_EQ(run(j2, dir_ / "jobs.log"), 0) << slurp(dir_ / "jobs.log");
  EXPECT_EQ(expect_cooling_points(jobs), csv);
  for (const char* p : kPoints)
    EXPECT_EQ(read_json(jobs / p / "cooling.json"), read_json(serial / p / "cooling.json")) << p;
  // Slurm: a task runs one point with `grangas run`; the sweep collects it and runs the rest.
  const fs::path slurm = dir_ / "slurm";
  ASSERT_EQ(run({GRANGAS_EXE, "sweep", "--slurm", spec_.string(), "--out", slurm.string()},
                dir_ / "slurm.log"),
            0)
      << slurp(dir_ / "slurm.log");
  const fs::path task = slurm / kPoints[1];
  ASSERT_EQ(run({GRANGAS_EXE, "run", (task / "config.toml").string(), "--out", task.string(), "-q"},
                dir_ / "task.log"),
            0)
      << slurp(dir_ / "task.log");
  ASSERT_EQ(run(sweep_args(slurm), dir_ / "collect.log"), 0) << slurp(dir_ / "collect.log");
  EXPECT_EQ(expect_cooling_points(slurm), csv);
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  ASSERT_EQ(run(under_mpirun(sweep_args(ranks)), dir_ / "mpi.log"), 0) << slurp(dir_ / "mpi.log");
  EXPECT_EQ(expect_cooling_points(ranks), csv);
  for (const char* p : kPoints)
    EXPECT_EQ(read_json(ranks / p / "cooling.json"), read_json(serial / p / "cooling.json")) << p;
}

TEST_F(SweepProtocols, CoolingThroughMpirunEqualsTheSerialRun) {
  const fs::path cfg = dir_ / "cool.toml";
  std::ofstream(cfg) << "[system]\nn_particles = 500\nvolume_fraction = 0.02\nrestitution = 0.6\n"
                        "[forcing]\nkind = \"none\"\n[run]\nprotocol = \"cooling\"\n"
                        "equilibration = 10\ncooling_collisions = 10\ncooling_samples = 8\n"
                        "replicas = 2\n";
  const fs::path a = dir_ / "serial", b = dir_ / "ranks";
  ASSERT_EQ(run({GRANGAS_EXE, "run", cfg.string(), "--out", a.string(), "-q"}, dir_ / "a.log"), 0)
      << slurp(dir_ / "a.log");
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  ASSERT_EQ(run(under_mpirun({GRANGAS_EXE, "run", cfg.string(), "--out", b.string(), "-q"}),
                dir_ / "b.log"),
            0)
      << slurp(dir_ / "b.log");
  // Bit for bit: the same JSON numbers (cooling.json holds no wall-clock field).
  EXPECT_EQ(read_json(b / "cooling.json"), read_json(a / "cooling.json"));
  for (const char* r : {"replica-0", "replica-1"})
    EXPECT_EQ(read_json(b / r / "cooling.json"), read_json(a / r / "cooling.json")) << r;
  EXPECT_EQ(h5_datasets(b / "replica-1" / "final.h5"), h5_datasets(a / "replica-1" / "final.h5"));
  EXPECT_FALSE(fs::exists(b / "results.h5"));
  EXPECT_EQ(read_json(b / "summary.json")["analysis"], read_json(a / "summary.json")["analysis"]);
}

TEST_F(SweepProtocols, ARerunRetriesAFailedPoint) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(sweep_args(out), dir_ / "first.log"), 0) << slurp(dir_ / "first.log");
  const std::string csv = slurp(out / "sweep.csv");
  // What a point that failed (a full disk, a killed process) leaves: a failed summary.json.
  const fs::path p = out / kPoints[0];
  std::ofstream(p / "summary.json", std::ios::trunc)
      << R"({"status": "failed", "error": "disk full", "exit_code": 1})"
      << "\n";
  fs::remove(p / "cooling.json");
  ASSERT_EQ(run(sweep_args(out), dir_ / "again.log"), 0) << slurp(dir_ / "again.log");
  EXPECT_EQ(read_json(p / "summary.json")["status"], "ok");
  EXPECT_TRUE(fs::exists(p / "cooling.json"));
  EXPECT_EQ(slurp(out / "sweep.csv"), csv);
}

}  // namespace
}  // namespace grangas
