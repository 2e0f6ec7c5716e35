// run/memory_estimate.hpp — the memory a run's plan needs, and the memory this machine has,
// so that a run that cannot fit is refused before anything is written (run/plan_checks.hpp)
// and `grangas run --dry-run` can say how much it will take.
//
// The model (docs/performance.md has the measurements behind the constants): a replica peaks
// either in its event loop (the engine's arrays, scratch included, plus one snapshot) or in
// the correlation pass (the engine without its scratch, the samplers' copies of the state,
// and the FFT grid of single-precision reals, 2 G^2 (G/2 + 1) of them). Replicas run at once
// add up; a process's own libraries and plans are a fixed 32 MiB.
#pragma once
#include <string>

#include "io/config.hpp"

namespace grangas {

struct RunPlan;

struct MemoryEstimate {
  double engine = 0;    // one replica's engine, scratch included (bytes)
  double fft_grid = 0;  // one replica's FFT grid (0 without long-range correlations)
  double replica = 0;   // one replica's peak
  unsigned replicas_at_once = 1;
  double total = 0;  // the process's peak: replicas at once x replica + fixed
};
MemoryEstimate estimate_memory(const Config& c, const RunPlan& p, unsigned replicas_at_once,
                               unsigned engine_threads);

// The engine part alone (the bytes of engine::Engine::bytes() the model predicts for N
// particles in the plan's box; `forced` with global kicks).
double estimate_engine_bytes(const RunPlan& p, unsigned engine_threads);

struct MachineMemory {
  double available = 0;  // bytes this process may still allocate (0 = unknown)
  std::string source;    // "MemAvailable", "cgroup limit", ...
};
// The smallest of /proc/meminfo's MemAvailable (else sysconf's available pages) and the room
// left under this process's cgroup memory limit (v2 memory.max, v1 memory.limit_in_bytes).
MachineMemory machine_memory();

// "3.2 GB" (decimal units, 2-3 significant digits).
std::string format_bytes(double bytes);

}  // namespace grangas
