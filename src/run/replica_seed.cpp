// run/replica_seed.cpp — each replica's seed and share of the data sets (see replica.hpp);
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

}  // namespace grangas
