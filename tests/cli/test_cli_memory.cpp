// tests/cli/test_cli_memory.cpp — a whole `grangas run` stays within the memory model
// (run/memory_estimate.hpp), measured as bench/bench_run does: the child's peak resident
// memory (wait4's ru_maxrss).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "io/config.hpp"
#include "run/memory_estimate.hpp"
#include "run/plan.hpp"

namespace grangas_cli_test {
namespace {

// bench_run's short run (every phase that allocates happens in it) at N particles, on two
// engine threads whatever the machine (the model's constants depend on the thread count).
std::vector<std::string> run_settings(long n) {
  return {"system.n_particles=" + std::to_string(n), "run.data_sets=2", "run.data_set_interval=5",
          "run.equilibration=1", "engine.threads=2"};
}

// The peak resident memory of `grangas run` with those settings, in bytes (-1: it failed).
double run_peak(const fs::path& out, long n) {
  std::vector<std::string> args = {GRANGAS_EXE, "run", "--quiet", "--out", out.string()};
  for (const std::string& s : run_settings(n)) {
    args.push_back("--set");
    args.push_back(s);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  if (wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return -1;
  return 1024.0 * double(ru.ru_maxrss);  // kilobytes on Linux
}

double model_replica(long n) {
  const grangas::Config c = grangas::parse_config("", run_settings(n));
  return grangas::estimate_memory(c, grangas::make_plan(c), 1, 2).replica;
}

// The run's part of the peak grows with N no faster than the model's bytes of one replica
// (engine, scratch, snapshot, correlation pass, FFT grid: an upper bound by construction, its
// engine part checked against Engine::bytes() by PlanChecks.MemoryModelMatchesTheEngine). The
// difference of two sizes cancels what does not grow with N (libraries, FFTW plans, run.log).
// Measured (2 cores, Debian 12, glibc 2.36): 35.2-35.3 MB between N = 2,000 and 100,000 against
// the model's 39.5 (89 %; the same run from a longer --out path: +0.6 MB); with the allocator
// setting of run/allocator.hpp compiled out (memory freed between phases stays in the heap and
// serves the next large blocks) 43.9-44.2 MB, 112 %, which fails.
TEST_F(Cli, ARunsPeakMemoryGrowsWithNoMoreThanTheModelSays) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's allocator has its own memory layout";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "AddressSanitizer's allocator has its own memory layout";
#endif
#endif
  const long small = 2000, large = 100000;
  const double a = run_peak(dir_ / "small", small), b = run_peak(dir_ / "large", large);
  ASSERT_GT(a, 0);
  ASSERT_GT(b, 0);
  const double grown = b - a, model = model_replica(large) - model_replica(small);
  std::printf("peak %.1f MB at N = %ld, %.1f MB at N = %ld: %.1f MB more, model %.1f MB\n", a / 1e6,
              small, b / 1e6, large, grown / 1e6, model / 1e6);
  EXPECT_LE(grown, model);
}

}  // namespace
}  // namespace grangas_cli_test
