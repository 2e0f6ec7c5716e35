// bench/bench_run.cpp — memory and speed of a whole `grangas run` process.
//
// Runs the grangas executable as a child process on the paper's largest system (N = 477,500,
// nu = 21.4 %, e = 0.5, global kicks, the default measurements: distributions, Sonine
// coefficients, velocity correlations with the FFT grid) and prints the child's peak resident
// memory (wait4's ru_maxrss: the whole process, libraries, engine, samplers, checkpoints),
// per particle, with its wall and CPU time. A short run (2 data sets of 5 collision times after
// 2 collisions per particle of equilibration) has the same peak as a long one: every phase that
// allocates (engine, data set, correlation pass, checkpoint) happens in it.
// With --python the same run goes through grangas.run in the build's Python package (one
// interpreter process), and the peak of an interpreter that only imports grangas is printed
// beside it: the run's part is the difference (the allocator setting is the run's, whichever
// front end starts it: run/allocator.hpp).
//
//   build-dir/bench/bench_run [N] [extra grangas arguments, e.g. --threads 1]
//   build-dir/bench/bench_run N --python
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

struct Peak {
  int exit_code = -1;
  double bytes = 0, wall = 0, cpu = 0;
};

// Runs `args` as a child process: its exit code, peak resident memory (wait4's ru_maxrss),
// wall and CPU time.
Peak peak_of(std::vector<std::string> args) {
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return {};
  if (pid == 0) {
    execv(cargs[0], cargs.data());
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  if (wait4(pid, &status, 0, &ru) != pid) return {};
  Peak p;
  p.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  p.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  p.cpu = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
          1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  p.bytes = 1024.0 * double(ru.ru_maxrss);  // kilobytes on Linux
  return p;
}

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 477500;
  char dir_template[] = "/tmp/grangas-bench-run-XXXXXX";
  if (!mkdtemp(dir_template)) return 1;
  const std::string out = std::string(dir_template) + "/run";
  std::vector<std::string> args = {GRANGAS_EXE,
                                   "run",
                                   "--quiet",
                                   "--out",
                                   out,
                                   "--set",
                                   "system.n_particles=" + std::to_string(n),
                                   "--set",
                                   "run.data_sets=2",
                                   "--set",
                                   "run.data_set_interval=5",
                                   "--set",
                                   "run.equilibration=2"};
  for (int k = 2; k < argc; ++k) args.push_back(argv[k]);
  const bool python = argc > 2 && std::string(argv[2]) == "--python";
  double base_bytes = 0;
  if (python) {
#ifdef GRANGAS_PYTHON
    setenv("PYTHONPATH", GRANGAS_PYTHONPATH, 1);
    const Peak base = peak_of({GRANGAS_PYTHON, "-c", "import grangas"});
    const std::string code = "import grangas; grangas.run(out='" + out +
                             "', progress=False, system={'n_particles': " + std::to_string(n) +
                             "}, run={'data_sets': 2, 'data_set_interval': 5, "
                             "'equilibration': 2})";
    args = {GRANGAS_PYTHON, "-c", code};
    std::printf("[bench_run] python3 -c 'import grangas': peak %.0f MB\n", base.bytes / 1e6);
    base_bytes = base.bytes;
#else
    std::printf("[bench_run] built without the Python package\n");
    return 1;
#endif
  }
  const Peak p = peak_of(args);
  std::printf(
      "[bench_run] %s N=%ld (default measurements, 2 data sets): exit %d, "
      "peak %.0f MB = %.0f B/particle, wall %.1f s, CPU %.1f s\n",
      python ? "grangas.run (Python)" : "grangas run", n, p.exit_code, p.bytes / 1e6,
      p.bytes / double(n), p.wall, p.cpu);
  if (python)
    std::printf("[bench_run] beyond the interpreter with grangas imported: %.0f B/particle\n",
                (p.bytes - base_bytes) / double(n));
  std::string rm = std::string("rm -rf '") + dir_template + "'";
  if (std::system(rm.c_str()) != 0) return 1;
  return p.exit_code == 0 ? 0 : 1;
}
