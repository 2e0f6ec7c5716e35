// Whole sweeps of the grangas binary: the table of a serial sweep, of one with -j 2 and of
// one under `mpirun -np 2` agree byte for byte; a failing point is recorded and the others finish;
// an interrupted sweep continues without redoing finished points; bad input exits 2 and writes
// nothing; --slurm prepares points that `grangas run` accepts; replicas pool their data sets
// and give the same run on threads and on MPI ranks; under mpirun a locked directory is exit 2
// and a SIGTERM to mpirun leaves checkpoints that resume to the uninterrupted run.
#include <fcntl.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <cstdlib>

#include "io/run_dir_lock.hpp"
#include "sweep/sweep_fixture.hpp"

namespace grangas {
namespace {

using namespace testing_util;

const char* kSweep = R"(
[base.system]
n_particles = 300
[base.run]
equilibration = 10
data_sets = 4
data_set_interval = 5
[base.measure]
correlations = false
[base.output]
checkpoint_seconds = 0.001
[grid]
"system.restitution" = [0.4, 0.8]
"run.seed" = [1, 2]
)";
const char* kPoints[] = {"restitution=0.4_seed=1", "restitution=0.4_seed=2",
                         "restitution=0.8_seed=1", "restitution=0.8_seed=2"};

class Sweep : public SweepFixture {
 protected:
  Sweep() : SweepFixture(kSweep) {}
};

TEST_F(Sweep, SerialAndMpiGiveTheSameTable) {
  const fs::path serial = dir_ / "serial";
  ASSERT_EQ(run(sweep_args(serial), dir_ / "serial.log"), 0) << slurp(dir_ / "serial.log");
  const std::string csv = slurp(serial / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;
  EXPECT_EQ(csv.find("pending"), std::string::npos);
  for (const char* p : kPoints)
    for (const char* f : {"config.toml", "summary.json", "results.h5", "run.log", "checkpoint.bin"})
      EXPECT_TRUE(fs::exists(serial / p / f)) << p << "/" << f;
  EXPECT_FALSE(h5_datasets(serial / "sweep.h5").empty());
  // -j 2: two points at once in this process, the same table.
  const fs::path jobs = dir_ / "jobs";
  std::vector<std::string> j2 = sweep_args(jobs);
  j2.insert(j2.end(), {"-j", "2"});
  ASSERT_EQ(run(j2, dir_ / "jobs.log"), 0) << slurp(dir_ / "jobs.log");
  EXPECT_EQ(slurp(jobs / "sweep.csv"), csv);
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  const fs::path par = dir_ / "mpi";
  ASSERT_EQ(run(under_mpirun(sweep_args(par), 2), dir_ / "mpi.log"), 0) << slurp(dir_ / "mpi.log");
  EXPECT_EQ(slurp(par / "sweep.csv"), csv);
  EXPECT_EQ(h5_datasets(par / "sweep.h5"), h5_datasets(serial / "sweep.h5"));
  for (const char* p : kPoints)
    EXPECT_EQ(physics(par / p / "summary.json"), physics(serial / p / "summary.json")) << p;
}

TEST_F(Sweep, AFailingPointIsRecordedAndTheOthersFinish) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  fs::copy_file(spec_, out / "sweep.toml");
  std::ofstream(out / kPoints[2]) << "a file where the point's directory should be\n";
  EXPECT_EQ(run(sweep_args(out), dir_ / "out.log"), 1) << slurp(dir_ / "out.log");
  const std::string csv = slurp(out / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_NE(csv.find(std::string(kPoints[2]) + ",0.8,1,failed,1,"), std::string::npos) << csv;
  for (int i : {0, 1, 3}) {
    EXPECT_NE(csv.find(std::string(kPoints[i]) + ",0." + (i < 2 ? "4" : "8")), std::string::npos);
    EXPECT_TRUE(fs::exists(out / kPoints[i] / "summary.json")) << kPoints[i];
  }
  EXPECT_EQ(std::count(csv.begin(), csv.end(), ',') > 0, true);
  EXPECT_EQ(csv.find("pending"), std::string::npos) << csv;
}

// Starts `args` with stdout to `log` and stderr into a pipe filled to the brim beforehand, so
// that the child's first write to stderr blocks until the test reads the pipe (*read_end).
pid_t spawn_held(const std::vector<std::string>& args, const fs::path& log, int* read_end) {
  int fd[2];
  if (::pipe(fd) != 0) return -1;
  ::fcntl(fd[1], F_SETFL, O_NONBLOCK);
  const std::string page(4096, '.');
  while (::write(fd[1], page.data(), page.size()) > 0) {
  }
  while (::write(fd[1], ".", 1) > 0) {  // the last bytes of a partly filled page
  }
  ::fcntl(fd[1], F_SETFL, 0);  // the child's writes block (the flag is shared with it)
  const pid_t pid = ::fork();
  if (pid == 0) {
    FILE* f = std::fopen(log.c_str(), "a");
    if (f) ::dup2(fileno(f), 1);
    ::dup2(fd[1], 2);
    ::close(fd[0]);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(fd[1]);
  *read_end = fd[0];
  return pid;
}

// Reads the pipe to its end (the child's exit); returns what followed the filler.
std::string drain(int fd) {
  std::string all;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) != 0;)
    if (n > 0)
      all.append(buf, size_t(n));
    else if (errno != EINTR)
      break;
  ::close(fd);
  return all.substr(std::min(all.size(), all.find_first_not_of('.')));
}

// The serial sweep's first line on stderr is that of its first finished point (the runs in a
// sweep are quiet), so with stderr held full the sweep stops right after writing that point's
// table row, before the next point starts: the signal sent then is honoured between points on
// any machine, however fast the points are (no race with the sweep's end).
TEST_F(Sweep, InterruptedSweepContinuesWithoutRedoingFinishedPoints) {
  const fs::path ref = dir_ / "ref", out = dir_ / "out";
  ASSERT_EQ(run(sweep_args(ref), dir_ / "ref.log"), 0);
  std::vector<std::string> loud = sweep_args(out);
  loud.pop_back();  // no --quiet: the line per finished point is what holds the sweep
  int err = -1;
  const pid_t pid = spawn_held(loud, dir_ / "out.log", &err);
  ASSERT_GT(pid, 0);
  const bool first_done = wait_for_file(out / kPoints[0] / "summary.json", pid, 60);
  if (first_done) ::kill(pid, SIGTERM);
  const std::string stderr_text = drain(err);
  ASSERT_TRUE(first_done) << stderr_text;
  const int code = wait_exit(pid);
  EXPECT_EQ(code, 143) << stderr_text;
  EXPECT_NE(stderr_text.find(std::string(kPoints[0]) + ": ok"), std::string::npos) << stderr_text;
  EXPECT_NE(stderr_text.find("interrupted by SIGTERM"), std::string::npos) << stderr_text;
  EXPECT_FALSE(fs::exists(out / kPoints[1])) << "the next point was started after the signal";
  EXPECT_NE(slurp(out / "sweep.csv").find("pending"), std::string::npos);
  const auto t0 = fs::last_write_time(out / kPoints[0] / "summary.json");
  const std::string log0 = slurp(out / kPoints[0] / "run.log");
  EXPECT_EQ(run(sweep_args(out), dir_ / "again.log"), 0) << slurp(dir_ / "again.log");
  EXPECT_EQ(fs::last_write_time(out / kPoints[0] / "summary.json"), t0);
  EXPECT_EQ(slurp(out / kPoints[0] / "run.log"), log0);
  EXPECT_EQ(slurp(out / "sweep.csv"), slurp(ref / "sweep.csv"));
}

TEST_F(Sweep, BadInputExitsTwoAndWritesNothing) {
  std::ofstream(spec_, std::ios::app) << "\"system.volume_fraction\" = [0.2, 0.6]\n";
  const fs::path out = dir_ / "out";
  EXPECT_EQ(run(sweep_args(out), dir_ / "bad.log"), 2);
  const std::string err = slurp(dir_ / "bad.log");
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("system.volume_fraction = 0.6"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  // A directory holding another sweep is refused, and left as it was.
  fs::create_directories(out);
  std::ofstream(out / "sweep.toml") << "[grid]\n";
  std::ofstream(spec_, std::ios::trunc) << kSweep;
  EXPECT_EQ(run(sweep_args(out), dir_ / "other.log"), 2);
  EXPECT_EQ(slurp(out / "sweep.toml"), "[grid]\n");
}

TEST_F(Sweep, SlurmPreparesPointsThatRunAndAreCollected) {
  const fs::path out = dir_ / "slurm";
  ASSERT_EQ(run({GRANGAS_EXE, "sweep", "--slurm", spec_.string(), "--out", out.string()},
                dir_ / "slurm.log"),
            0)
      << slurp(dir_ / "slurm.log");
  const std::string script = slurp(out / "sweep.slurm");
  EXPECT_NE(script.find("#SBATCH --array=0-3"), std::string::npos) << script;
  EXPECT_EQ(slurp(out / "points.txt"), std::string(kPoints[0]) + "\n" + kPoints[1] + "\n" +
                                           kPoints[2] + "\n" + kPoints[3] + "\n");
  const fs::path p = out / kPoints[1];
  ASSERT_TRUE(fs::exists(p / "config.toml"));
  EXPECT_EQ(run({GRANGAS_EXE, "run", (p / "config.toml").string(), "--out", p.string(), "-q"},
                dir_ / "task.log"),
            0)
      << slurp(dir_ / "task.log");
  const auto t = fs::last_write_time(p / "summary.json");
  // A second `grangas run` into the finished point is refused; the sweep collects the table.
  EXPECT_EQ(run({GRANGAS_EXE, "run", (p / "config.toml").string(), "--out", p.string(), "-q"},
                dir_ / "again.log"),
            2);
  EXPECT_EQ(run(sweep_args(out), dir_ / "collect.log"), 0) << slurp(dir_ / "collect.log");
  EXPECT_EQ(fs::last_write_time(p / "summary.json"), t);
  EXPECT_EQ(slurp(out / "sweep.csv").find("pending"), std::string::npos);
}

TEST_F(Sweep, ReplicasPoolTheirDataSetsOnThreadsAndOnRanks) {
  const fs::path cfg = dir_ / "rep.toml";
  std::ofstream(cfg) << "[system]\nn_particles = 300\n[run]\nequilibration = 10\ndata_sets = 5\n"
                        "data_set_interval = 5\nreplicas = 2\n[measure]\ncorrelations = false\n";
  const fs::path a = dir_ / "threads", b = dir_ / "ranks";
  ASSERT_EQ(run({GRANGAS_EXE, "run", cfg.string(), "--out", a.string(), "-q"}, dir_ / "a.log"), 0)
      << slurp(dir_ / "a.log");
  const nlohmann::json s = physics(a / "summary.json");
  EXPECT_EQ(s["samples"], 5);
  ASSERT_EQ(s["replicas"].size(), 2u);
  EXPECT_EQ(s["replicas"][0]["samples"], 3);
  EXPECT_EQ(s["replicas"][1]["samples"], 2);
  EXPECT_NE(s["replicas"][0]["seed"], s["replicas"][1]["seed"]);
  EXPECT_TRUE(fs::exists(a / "replica-1" / "checkpoint.bin"));
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  ASSERT_EQ(run(under_mpirun({GRANGAS_EXE, "run", cfg.string(), "--out", b.string(), "-q"}, 2),
                dir_ / "b.log"),
            0)
      << slurp(dir_ / "b.log");
  EXPECT_EQ(physics(b / "summary.json"), s);
  EXPECT_EQ(h5_datasets(b / "results.h5"), h5_datasets(a / "results.h5"));
}

// Under mpirun a run gets the validation of the serial run: a steady run without forcing at
// e < 1 (which cannot hold) is refused once, exit 2, nothing written.
TEST_F(Sweep, MpiRunRefusesWhatTheSerialRunRefuses) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  const fs::path out = dir_ / "out";
  EXPECT_EQ(run(under_mpirun({GRANGAS_EXE, "run", "--out", out.string(), "-q", "--set",
                              "system.n_particles=300", "--set", "forcing.kind=none"},
                             2),
                dir_ / "mpi.log"),
            2)
      << slurp(dir_ / "mpi.log");
  const std::string log = slurp(dir_ / "mpi.log");
  // Said once, by rank 0 (mpirun adds its own lines about the exit code).
  const size_t first = log.find("grangas: error: forcing.kind = \"none\"");
  EXPECT_NE(first, std::string::npos) << log;
  EXPECT_EQ(log.find("grangas: error:", first + 1), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
}

// A sweep directory held by another process is bad input under mpirun too: exit 2 (rank 0's
// InputError is passed to MPI_Abort, which mpirun returns), one line, and nothing run.
TEST_F(Sweep, MpiSweepIntoALockedDirectoryExitsTwo) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  const fs::path out = dir_ / "out";  // a sweep directory another sweep holds
  fs::create_directories(out);
  fs::copy_file(spec_, out / "sweep.toml");
  RunDirLock held(out);
  EXPECT_EQ(run(under_mpirun(sweep_args(out), 2), dir_ / "mpi.log"), 2) << slurp(dir_ / "mpi.log");
  const std::string log = slurp(dir_ / "mpi.log");
  const size_t first = log.find("grangas: error: rank 0: ");
  EXPECT_NE(first, std::string::npos) << log;
  EXPECT_NE(log.find("is in use by grangas process " + std::to_string(::getpid())),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("grangas: error:", first + 1), std::string::npos) << log;
  for (const char* p : kPoints) EXPECT_FALSE(fs::exists(out / p)) << p;
}

// SIGTERM to mpirun: Open MPI forwards it to the ranks, which write their checkpoints and stop
// (rank 0 says so); mpirun itself then exits 1, whatever the ranks return (orterun's signal
// handler sets its exit status to 1 before it ends the job; docs/sweep.md). The checkpoints
// resume under mpirun to the run that was never interrupted, bit for bit.
TEST_F(Sweep, SigtermToMpirunLeavesCheckpointsThatResume) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  // The signal goes to mpirun once both replicas have written a checkpoint; Open MPI passes it
  // on within some fraction of a second, and a run that finished before that proves nothing:
  // then the run is made 4x longer and tried again (~10^5 collisions per replica at first).
  const fs::path cfg = dir_ / "long.toml", out = dir_ / "out";
  int code = 0;
  std::string log;
  for (int sets = 16; sets <= 1024; sets *= 4) {
    fs::remove_all(out);
    std::ofstream(cfg) << "[system]\nn_particles = 1000\n[run]\nequilibration = 10\n"
                       << "data_sets = " << sets << "\ndata_set_interval = 10\nreplicas = 2\n"
                       << "[measure]\ncorrelations = false\n[output]\ncheckpoint_seconds = 0.001\n";
    const pid_t pid =
        spawn(under_mpirun({GRANGAS_EXE, "run", cfg.string(), "--out", out.string(), "-q"}, 2),
              dir_ / "mpi.log");  // `exec mpirun`: pid is mpirun's
    const bool started = wait_for_file(out / "replica-0" / "checkpoint.bin", pid, 60) &&
                         wait_for_file(out / "replica-1" / "checkpoint.bin", pid, 60);
    if (started) ::kill(pid, SIGTERM);
    code = started ? wait_exit(pid) : -1;
    log = slurp(dir_ / "mpi.log");
    ASSERT_TRUE(started) << log;
    if (!fs::exists(out / "summary.json")) break;  // else: it finished before the signal
  }
  EXPECT_EQ(code, 1) << log;  // Open MPI's, not grangas's: see above
  EXPECT_NE(log.find("interrupted by SIGTERM; checkpoints written"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const std::string run_log = slurp(out / "run.log");  // its last line says so, as serially
  EXPECT_NE(run_log.rfind("\ninterrupted by SIGTERM; checkpoints written"), std::string::npos)
      << run_log;
  ASSERT_EQ(run(under_mpirun({GRANGAS_EXE, "run", "--resume", out.string(), "-q"}, 2),
                dir_ / "resume.log"),
            0)
      << slurp(dir_ / "resume.log");
  const fs::path ref = dir_ / "ref";  // the same run, never interrupted, on threads
  ASSERT_EQ(run({GRANGAS_EXE, "run", cfg.string(), "--out", ref.string(), "-q"}, dir_ / "ref.log"),
            0)
      << slurp(dir_ / "ref.log");
  EXPECT_EQ(physics(out / "summary.json"), physics(ref / "summary.json"));
  EXPECT_EQ(h5_datasets(out / "results.h5"), h5_datasets(ref / "results.h5"));
}

}  // namespace
}  // namespace grangas
