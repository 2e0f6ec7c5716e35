// run/replica_seed.cpp — each replica's seed, share of the data sets and data-set times (see
// replica.hpp);
// apart from replica.cpp so that the checkpoint checks (and their fuzz target) need no engine loop.
#include "core/random.hpp"
#include "run/replica.hpp"

namespace grangas {

uint64_t replica_seed(uint64_t run_seed, uint32_t replica, uint32_t replicas) {
  if (replicas <= 1) return run_seed;
  RandomStream rs(run_seed, Stream::ReplicaSeed, replica, 0);
  const uint64_t hi = rs.next_u32(), lo = rs.next_u32();
  return ((hi << 32) | lo) & 0x7FFFFFFFFFFFFFFFull;
}

uint32_t replica_data_sets(uint32_t data_sets, uint32_t replica, uint32_t replicas) {
  return data_sets / replicas + (replica < data_sets % replicas ? 1 : 0);
}

double data_set_time(const RunPlan& plan, uint64_t seed, double t_start, uint64_t k) {
  // Absolute target times (no accumulated round-off). Kick events come every plan.kick_interval
  // at fixed times; a data set taken at a fixed phase of that cycle is biased (just before a
  // kick T is lowest and a2 highest), so set k is shifted by u_k in [0, 1) kick intervals,
  // u_k keyed by k alone: resumed and extended runs draw the same shifts (docs/measurements.md).
  const double base = t_start + double(k + 1) * plan.data_set_interval;
  if (!plan.forced) return base;
  RandomStream rs(seed, Stream::SamplePhase, k, 0);
  return base + rs.uniform() * plan.kick_interval;
}

}  // namespace grangas
