// bench/bench_measure.cpp — cost of one data set's measurements at the paper's largest system
// (N = 477,500, nu = 21.4 %, L = 105.3, r_max = 30 sigma). Target: correlations <= 5 s per data
// set on 2 cores. The configuration is a jittered simple-cubic lattice (79^3 sites of spacing
// 1.333 sigma, first N used) with Gaussian velocities: the pair counts per shell, which set the
// cost, are those of the real fluid to within its g(r).
#include <benchmark/benchmark.h>

#include "core/random.hpp"
#include "measure/sampler.hpp"
#include "measure/velocity_correlation.hpp"

namespace {

using grangas::Snapshot;
using grangas::Vec3;

Snapshot paper_system() {
  const int side = 79, n = 477500;
  const double L = 105.3, a = L / side;
  grangas::RandomStream r(1, grangas::Stream::Test, 0, 0);
  Snapshot s;
  s.box_length = L;
  for (int i = 0; i < side * side * side && int(s.pos.size()) < n; ++i) {
    const int x = i / (side * side), y = (i / side) % side, z = i % side;
    auto jit = [&]() { return 0.15 * (2 * r.uniform() - 1); };
    s.pos.push_back({(x + 0.5) * a + jit(), (y + 0.5) * a + jit(), (z + 0.5) * a + jit()});
    s.vel.push_back({r.normal(), r.normal(), r.normal()});
    s.id.push_back(uint32_t(i));
  }
  return s;
}

void BM_CorrelationPass(benchmark::State& state) {
  const Snapshot s = paper_system();
  grangas::measure::MeasureParams cfg;
  cfg.threads = int(state.range(0));
  grangas::measure::CorrelationPass pass(cfg, s.box_length);
  for (auto _ : state) {
    auto c = pass.compute(s.pos, s.vel, 1.0);
    benchmark::DoNotOptimize(c.parallel.data());
  }
  state.counters["grid"] = pass.grid() ? pass.grid()->grid() : 0;
  state.counters["shells"] = pass.shells().n;
}
BENCHMARK(BM_CorrelationPass)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(2)
    ->UseRealTime();

// Everything a run driver pays per data set with correlations off (DSMC): T, histogram, f, g,
// f~, Sonine by Eq. 20 / 21 / histogram.
void BM_DistributionPass(benchmark::State& state) {
  const Snapshot s = paper_system();
  grangas::measure::MeasureParams cfg;
  cfg.correlations = false;
  grangas::measure::Sampler sampler(cfg, s.box_length);
  for (auto _ : state) sampler.add(s);
}
BENCHMARK(BM_DistributionPass)->Unit(benchmark::kMillisecond)->UseRealTime();

// The full Sampler::add with correlations on, as the run driver calls it.
void BM_SamplerAdd(benchmark::State& state) {
  const Snapshot s = paper_system();
  grangas::measure::MeasureParams cfg;
  grangas::measure::Sampler sampler(cfg, s.box_length);
  for (auto _ : state) sampler.add(s);
}
BENCHMARK(BM_SamplerAdd)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
