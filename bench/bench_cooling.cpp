// bench/bench_cooling.cpp — cost per collision of free cooling, decade by decade of T.
//
// The homogeneous cooling state of N = 4000 spheres at nu = 1 %, e = 0.5 (L = 59 < L_c = 163:
// it stays homogeneous), with the engine parameters the run driver gives a cooling run
// (run/plan.cpp engine_params; forcing off): 5 collisions per particle of elastic dynamics
// from the lattice, then e = 0.5 until T has fallen ten decades (~90 collisions per
// particle). Haff's law, T = T0 / (1 + t / t0)^2, gives the time of each decade; the engine
// advances decade by decade and the CPU time of each is divided by its collisions. Printed:
// ns per collision for each decade, and the ratio of the last decade's to the first's
// (counter last/first; flat is 1, the target is <= 1.5). Each iteration repeats the same
// deterministic trajectory; the per-decade times are summed over the iterations.
//
//   build-dir/bench/bench_cooling
//   build-dir/bench/bench_cooling --benchmark_min_time=5   more iterations, steadier ratios
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

#include "engine/engine.hpp"
#include "engine/initial_state.hpp"
#include "io/config.hpp"
#include "run/plan.hpp"
#include "theory/hcs.hpp"

namespace grangas {
namespace {

constexpr int kDecades = 10;

double cpu_seconds() {  // this process's CPU time: robust when other jobs share the cores
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

Config cooling_config() {
  return parse_config(
      "[system]\nn_particles = 4000\nvolume_fraction = 0.01\nrestitution = 0.5\n"
      "[forcing]\nkind = \"none\"\n[run]\nprotocol = \"cooling\"\n");
}

void BM_CoolingTenDecades(benchmark::State& state) {
  const Config config = cooling_config();
  const RunPlan plan = make_plan(config);
  EngineParams elastic = engine_params(plan, config);
  elastic.restitution = 1.0;
  elastic.threads = 1;
  EngineParams cooling = elastic;
  cooling.restitution = plan.restitution;
  std::array<double, kDecades> cpu{}, collisions{};
  uint64_t resorts = 0, total = 0;
  for (auto _ : state) {
    Engine warm(elastic, lattice_positions(plan.n, plan.box_length),
                maxwellian_velocities(plan.n, plan.temperature, 2026));
    warm.advance_to(5.0 * plan.collision_time);  // the lattice melted, velocities Maxwellian
    std::vector<Vec3> pos, vel;
    warm.state_by_id(pos, vel);
    const double t0_temperature = 2.0 * warm.kinetic_energy() / (3.0 * plan.n);
    const theory::HaffLaw haff =
        theory::haff_law(plan.restitution, plan.volume_fraction, t0_temperature,
                         theory::a2_hcs(3, plan.restitution));
    Engine eng(cooling, pos, vel, 0.0);
    const uint64_t rebuilds0 = eng.stats().rebuilds;
    double iteration = 0;
    for (int k = 0; k < kDecades; ++k) {
      // T = T0 10^-(k+1) at t = t0 (10^((k+1)/2) - 1).
      const double t = haff.t0 * (std::pow(10.0, 0.5 * (k + 1)) - 1.0);
      const uint64_t c0 = eng.stats().collisions;
      const double start = cpu_seconds();
      eng.advance_to(t);
      const double dt = cpu_seconds() - start;
      iteration += dt;
      cpu[k] += dt;
      collisions[k] += double(eng.stats().collisions - c0);
    }
    state.SetIterationTime(iteration);
    resorts += eng.stats().rebuilds - rebuilds0;
    total += eng.stats().collisions;
    const double t_end = 2.0 * eng.kinetic_energy() / (3.0 * plan.n);
    state.counters["T_end/T0"] = t_end / t0_temperature;
  }
  std::printf("[bench_cooling] N=%u nu=%.2f%% e=%.2f, %d decades of T, ns per collision (CPU):\n",
              plan.n, 100 * plan.volume_fraction, plan.restitution, kDecades);
  for (int k = 0; k < kDecades; ++k)
    std::printf("[bench_cooling]   decade %2d (T/T0 1e-%d..1e-%d): %6.0f ns, %8.0f collisions\n",
                k + 1, k, k + 1, 1e9 * cpu[k] / collisions[k], collisions[k] / state.iterations());
  const double first = cpu[0] / collisions[0], last = cpu[kDecades - 1] / collisions[kDecades - 1];
  std::printf(
      "[bench_cooling] last/first = %.2f (flat: 1; target <= 1.5); %.3g re-sorts per "
      "collision\n",
      last / first, double(resorts) / double(total));
  std::fflush(stdout);
  state.counters["last/first"] = last / first;
  double all_cpu = 0, all_collisions = 0;
  for (int k = 0; k < kDecades; ++k) all_cpu += cpu[k], all_collisions += collisions[k];
  state.counters["ns/collision"] = 1e9 * all_cpu / all_collisions;
  state.counters["resorts/collision"] = double(resorts) / double(total);
}

BENCHMARK(BM_CoolingTenDecades)
    ->Name("cooling/nu=1%/N=4000/e=0.5/ten_decades")
    ->UseManualTime()
    ->MinTime(2.0)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grangas

BENCHMARK_MAIN();
