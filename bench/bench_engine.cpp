// bench/bench_engine.cpp — speed and memory of the event-driven engine on the paper's systems.
//
// Cases (box L = 105.3 throughout, T ~ 1):
//   heated/nu=4.29%   N =  95,495, e = 0.5, every particle kicked pairwise every 0.1 mean
//   heated/nu=21.4%   N = 477,500            collision times (Enskog), F from the Enskog
//                                            balance F = (1 - e^2) w_E T / 6 at T = 1
//   elastic/nu=21.4%  N = 477,500, e = 1, no forcing
//   mixture/heated    N = 477,500, sigma 1 and 2, m 1 and 8, x = 0.5, nu = 21.4 %, e = 0.5
//                     (docs/mixtures.md; L = 173.9), tau and F from theory/mixture at T = 1
// with w_E = 4 n chi sqrt(pi T), chi = (1 - nu/2) / (1 - nu)^3. Each case equilibrates for
// 2 mean collision times, then every iteration runs one "data set" of 10 mean collision
// times. Each case names its threads (1, or all cores: engine.threads = 0). Counters:
// collisions/s, kicks/s, cell crossings/s (per second of wall time), threads, wall seconds per data
// set, the same per second of this process's CPU time (collisions/cpu_s, cpu_s/dataset: what to
// quote on a shared machine), the engine's bytes() per particle and the peak resident memory per
// particle during the run (VmHWM, reset after construction through /proc/self/clear_refs, minus the
// resident size before the engine existed). Every case runs in its own child process (a later
// case in the same process under-reported its peak), after one line of the machine's memory
// latency (--no-calibrate skips it), which tells a slow day from a slow engine.
//
//   build-dir/bench/bench_engine                      the four cases, 2 iterations each
//   build-dir/bench/bench_engine --benchmark_filter=heated/nu=21
//   build-dir/bench/bench_engine --scaling            N = 1e4 .. 1e7 (docs/performance.md)
#include <benchmark/benchmark.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "engine/engine.hpp"
#include "engine/huge_alloc.hpp"
#include "engine/initial_state.hpp"
#include "theory/mixture.hpp"

namespace grangas {
namespace {

struct Case {
  uint32_t n;
  double nu, e;
  bool heated;
  unsigned threads;      // 0 = all cores
  double data_set = 10;  // mean collision times per iteration
  // The two-species mixture of docs/mixtures.md: sigma 1 and 2, m 1 and 8, x = 0.5 (species
  // k % 2), nu = sum n_s pi sigma_s^3 / 6; tau and F from theory/mixture at T = 1.
  bool mixture = false;
};

// A field of /proc/self/status, in bytes (0 if unavailable).
double status_bytes(const char* field) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::string key = std::string(field) + ":";
  while (std::getline(f, line))
    if (line.compare(0, key.size(), key) == 0) return 1024.0 * std::stod(line.substr(key.size()));
  return 0;
}
double cpu_seconds() {  // this process's CPU time: robust when other jobs share the cores
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
bool reset_peak() {  // Linux >= 4.0: "5" resets VmHWM to the current resident size
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  return bool(f);
}

std::string fmt_name(bool heated, uint32_t n, unsigned threads) {
  return std::string("scaling/") + (heated ? "heated" : "elastic") +
         "/nu=21.4%/N=" + std::to_string(n) +
         "/threads=" + (threads ? std::to_string(threads) : std::string("all"));
}

void run_case(benchmark::State& state, Case c) {
  const theory::MixtureState mx{{{1, 1, 0.5}, {2, 8, 0.5}}, {c.e, c.e, c.e, c.e}, c.nu};
  const double sigma3 = c.mixture ? 4.5 : 1.0;  // <sigma^3>
  const double box = std::cbrt(c.n * M_PI * sigma3 / 6.0 / c.nu);
  const double density = c.n / (box * box * box);
  const double chi = (1.0 - c.nu / 2.0) / std::pow(1.0 - c.nu, 3);
  double omega = 4.0 * density * chi * std::sqrt(M_PI);  // Enskog, T = 1
  if (c.mixture) {                                       // sum_s x_s sum_t nu_st at T_s = 1
    const auto nu = theory::collision_frequencies(mx, {1.0, 1.0});
    omega = 0.5 * (nu[0] + nu[1] + nu[2] + nu[3]);
  }
  const double tau = 1.0 / omega;  // mean collision time
  EngineParams p;
  p.box_length = box;
  p.restitution = c.e;
  p.guard_speed = 1e-8;
  p.collapse_window = 1e-6 * 1048576.0 * tau / (5.0 * c.n);  // as the run driver sets it
  const double f = c.mixture ? theory::heated_strength(mx, 1.0) : (1.0 - c.e * c.e) * omega / 6.0;
  if (c.heated) p.forcing = WhiteNoiseParams{f, 0.1 * tau, c.n & ~1u, 12345};
  std::vector<uint8_t> species;
  std::vector<double> mass;
  if (c.mixture) {
    p.mixture.species = {{1.0, 1.0}, {2.0, 8.0}};
    for (uint32_t k = 0; k < c.n; ++k) species.push_back(uint8_t(k % 2));
    for (uint32_t k = 0; k < c.n; ++k) mass.push_back(k % 2 ? 8.0 : 1.0);
  }
  if (c.heated)  // the re-sort schedule as the run driver sets it (src/run/plan.cpp)
    p.reorder_interval = 2.0 * tau;
  else
    p.reorder_collisions = c.n;
  p.threads = c.threads;

  const double rss0 = status_bytes("VmRSS");
  std::unique_ptr<Engine> eng;
  {
    if (c.mixture) {
      eng = std::make_unique<Engine>(p, lattice_positions(c.n, box, 2.0),
                                     maxwellian_velocities(c.n, 1.0, 2026, mass), 0, 0, species);
    } else {
      const auto pos = lattice_positions(c.n, box);
      const auto vel = maxwellian_velocities(c.n, 1.0, 2026);
      eng = std::make_unique<Engine>(p, pos, vel);
    }
  }
  const bool peak_ok = reset_peak();
  eng->advance_to(2.0 * tau);  // equilibrate: melt the lattice, heated T settles near 1

  using clock = std::chrono::steady_clock;
  double wall = 0, data_sets = 0;
  const EngineStats s0 = eng->stats();
  const double cpu0 = cpu_seconds();
  for (auto _ : state) {
    const auto t0 = clock::now();
    eng->advance_to(eng->time() + c.data_set * tau);
    const double dt = std::chrono::duration<double>(clock::now() - t0).count();
    state.SetIterationTime(dt);
    wall += dt;
    data_sets += 1;
  }
  const double cpu = cpu_seconds() - cpu0;
  const EngineStats& s = eng->stats();
  const double coll = double(s.collisions - s0.collisions), kicks = double(s.kicks - s0.kicks),
               cross = double(s.cell_crossings - s0.cell_crossings);
  const double peak = peak_ok ? (status_bytes("VmHWM") - rss0) / c.n : 0.0;
  const double bytes = double(eng->bytes()) / c.n;
  state.counters["collisions/s"] = coll / wall;
  state.counters["kicks/s"] = kicks / wall;
  state.counters["crossings/s"] = cross / wall;
  state.counters["s/dataset"] = wall / data_sets;
  state.counters["collisions/cpu_s"] = coll / cpu;
  state.counters["cpu_s/dataset"] = cpu / data_sets;
  state.counters["engine_B/particle"] = bytes;
  state.counters["peak_B/particle"] = peak;
  state.counters["threads"] = eng->threads();
  const double temperature = 2.0 * eng->kinetic_energy() / (3.0 * c.n);
  std::printf(
      "[bench_engine] %s nu=%.2f%% N=%u e=%.2f threads=%u kernel=%s: %.0f collisions/s (wall), "
      "%.0f per CPU second, %.0f kicks/s, %.0f crossings/s, %.2f s per data set (%g collision "
      "times), "
      "%.2f CPU s; T=%.4f, engine %.0f B/particle, peak %.0f B/particle\n",
      c.mixture  ? "mixture (sigma 1:2, m 1:8) heated"
      : c.heated ? "heated"
                 : "elastic",
      100 * c.nu, c.n, c.e, eng->threads(), eng->kernel_name(), coll / wall, coll / cpu,
      kicks / wall, cross / wall, wall / data_sets, c.data_set, cpu / data_sets, temperature, bytes,
      peak);
  std::fflush(stdout);
}

struct Named {
  std::string name;
  Case c;
};

// The default cases, or with --scaling the table of docs/performance.md: N = 1e4 .. 1e7 at
// nu = 21.4 %, elastic and heated, one thread and all cores (data sets shortened at large
// N: the rate, not the statistics, is measured).
std::vector<Named> cases(bool scaling) {
  std::vector<Named> out;
  if (!scaling) {
    out = {
        {"engine/heated/nu=4.29%/N=95495/threads=1", {95495, 0.0429, 0.5, true, 1}},
        {"engine/heated/nu=21.4%/N=477500/threads=1", {477500, 0.214, 0.5, true, 1}},
        {"engine/heated/nu=21.4%/N=477500/threads=all", {477500, 0.214, 0.5, true, 0}},
        {"engine/elastic/nu=21.4%/N=477500/threads=1", {477500, 0.214, 1.0, false, 1}},
        {"engine/mixture/heated/nu=21.4%/N=477500/threads=1",
         {477500, 0.214, 0.5, true, 1, 10, true}},
    };
  } else {
    for (uint32_t n : {10000u, 100000u, 477500u, 2000000u, 10000000u})
      for (bool heated : {false, true})
        for (unsigned threads : {1u, 0u}) {
          if (!heated && threads == 0) continue;  // elastic: no batch work to share
          const double len = n >= 2000000u ? 2.0 : 10.0;
          out.push_back(
              {fmt_name(heated, n, threads), {n, 0.214, heated ? 0.5 : 1.0, heated, threads, len}});
        }
  }
  return out;
}

// Google Benchmark's --benchmark_filter (a regular expression; a leading '-' negates it),
// applied before forking so that unselected cases cost no process.
bool selected(const std::string& name, const std::string& filter) {
  if (filter.empty() || filter == "all" || filter == ".") return true;
  const bool negate = filter[0] == '-';
  const std::regex re(negate ? filter.substr(1) : filter);
  return std::regex_search(name, re) != negate;
}

void register_case(const Named& k, bool scaling) {
  benchmark::RegisterBenchmark(k.name.c_str(), [c = k.c](benchmark::State& st) { run_case(st, c); })
      ->Iterations(scaling ? 1 : 2)
      ->UseManualTime()
      ->Unit(benchmark::kSecond);
}

// The machine's speed where the event loop is bound, so that runs on different days (or a
// loaded and an idle machine) can be compared: the latency of a dependent load into a random
// 64-byte line of a 32 MB and a 256 MB huge-page array (a random cyclic permutation), per
// second of this process's CPU time.
void print_machine_latency() {
  double ns[2];
  const size_t sizes[2] = {size_t(32) << 20, size_t(256) << 20};
  for (int s = 0; s < 2; ++s) {
    const size_t lines = sizes[s] / 64;
    struct alignas(64) Line {
      uint64_t next;
    };
    std::vector<Line, detail::HugeAlloc<Line>> a(lines);
    std::vector<uint32_t> perm(lines);
    for (size_t k = 0; k < lines; ++k) perm[k] = uint32_t(k);
    std::mt19937_64 g(1);
    std::shuffle(perm.begin() + 1, perm.end(), g);
    for (size_t k = 0; k < lines; ++k) a[perm[k]].next = perm[(k + 1) % lines];
    const size_t steps = 4000000;
    uint64_t p = 0;
    const double t0 = cpu_seconds();
    for (size_t k = 0; k < steps; ++k) p = a[p].next;
    ns[s] = (cpu_seconds() - t0) / steps * 1e9;
    benchmark::DoNotOptimize(p);
  }
  std::printf(
      "[bench_engine] machine: dependent load %.0f ns at 32 MB, %.0f ns at 256 MB (per "
      "CPU second)\n",
      ns[0], ns[1]);
}

}  // namespace
}  // namespace grangas

int main(int argc, char** argv) {
  bool scaling = false, calibrate = true;
  std::string filter;
  for (int k = 1; k < argc;) {
    const std::string arg = argv[k];
    if (arg == "--scaling" || arg == "--no-calibrate") {  // ours: not Google Benchmark's
      if (arg == "--scaling") scaling = true;
      if (arg == "--no-calibrate") calibrate = false;
      for (int j = k; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      continue;
    }
    if (arg.rfind("--benchmark_filter=", 0) == 0) filter = arg.substr(19);
    ++k;
  }
  if (calibrate) grangas::print_machine_latency();
  // One case per child process: a case that runs after another in the same process reports a
  // peak that is too low (the earlier engine's pages are reused), and its memory layout
  // depends on what ran before it.
  const auto cases = grangas::cases(scaling);
  bool failed = false;
  for (const auto& k : cases) {
    if (!grangas::selected(k.name, filter)) continue;
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid < 0) return 1;
    if (pid == 0) {
      grangas::register_case(k, scaling);
      benchmark::Initialize(&argc, argv);
      if (benchmark::ReportUnrecognizedArguments(argc, argv)) _exit(1);
      benchmark::RunSpecifiedBenchmarks();
      benchmark::Shutdown();
      std::fflush(stdout);
      _exit(0);
    }
    int status = 0;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
      failed = true;
  }
  return failed ? 1 : 0;
}
