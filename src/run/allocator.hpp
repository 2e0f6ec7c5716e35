// run/allocator.hpp — the process's allocator setting a run needs to stay under its memory
// budget (~380 B/particle at N = 477,500, bench/bench_run). Called by every run entry point
// (run/run.hpp: the CLI, grangas.run from Python, mpirun's ranks) and by the CLI's main.
#pragma once

namespace grangas {

// glibc: blocks of 1 MiB and more are mapped and unmapped on their own, so that memory freed
// between phases (the engine's batch scratch, released before the correlation pass) leaves
// the process. glibc's default threshold moves up to the size of large blocks once they are
// freed, and blocks below it come from the heap: with it, bench_run's peak at N = 477,500 was
// 438-458 B/particle; with this, 378. Idempotent; a no-op elsewhere.
void use_run_allocator_settings();

}  // namespace grangas
