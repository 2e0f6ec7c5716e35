// run/allocator.hpp — the process's allocator setting a run needs to stay under its memory
// budget (~380 B/particle at N = 477,500, bench/bench_run). Called by every run entry point
// (run/run.hpp: the CLI, grangas.run from Python, mpirun's ranks) and by the CLI's main.
#pragma once

namespace grangas {

// glibc: blocks of 1 MiB and more are mapped and unmapped on their own, so that memory freed
// between phases (the engine's batch scratch, released before the correlation pass) leaves
// the process. glibc's default threshold moves up to the size of large blocks once they are
// freed, and blocks below it come from the heap, which then serves the correlation pass.
// bench_run at N = 477,500 (2-core EPYC VM, glibc 2.36, commit 1b63208, alternating): 483-491
// B/particle without it, 377 with it, for 3 % more CPU time (20.5-21.4 s against 21.3-21.7:
// the pages given back are faulted in again in each data set, ~26,000 faults per data set);
// through grangas.run 454 and 346 beyond the interpreter. Idempotent; a no-op elsewhere.
// Tests: Cli.ARunsPeakMemoryGrowsWithNoMoreThanTheModelSays, python.test_run_memory.
void use_run_allocator_settings();

}  // namespace grangas
