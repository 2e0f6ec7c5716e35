// sweep/sweep.hpp — `grangas sweep`: every point of a grid in its own run directory, a
// sweep table collecting their summaries, resumable, serial or shared out over MPI ranks.
//
// DIR/sweep.toml (the sweep file), DIR/<point>/ (a run directory each), DIR/sweep.csv and
// DIR/sweep.h5 (rewritten atomically after every point). A DIR that already holds the same
// sweep is continued: finished points are kept, interrupted ones resumed from their
// checkpoints. Exit code: 0 all points ok, 1 some failed (see the table), 2 bad input,
// 128 + signal when interrupted. See docs/sweep.md.
#pragma once
#include <string>
#include <vector>

#include "sweep/point_run.hpp"
#include "sweep/sweep_spec.hpp"

namespace grangas {

struct SweepOptions {
  std::string out_dir;
  bool quiet = false;  // no line per point
  int jobs = 1;        // points run at once in this process (not under mpirun)
};

// Refuses (InputError) a DIR that exists and holds something other than this sweep. Every
// rank calls it before anything is written, so a bad --out fails everywhere alike.
void check_sweep_dir(const SweepSpec& spec, const std::string& out_dir);
// Refuses (InputError) a sweep whose `jobs` largest points at once do not fit in memory
// (run/memory_estimate.hpp); run_sweep calls it before anything is written.
void check_sweep_memory(const SweepSpec& spec, int jobs);
// Writes DIR/sweep.toml and the table of what DIR already holds; returns the rows.
std::vector<PointOutcome> open_sweep_dir(const SweepSpec& spec, const std::string& out_dir);

// Runs the sweep in this process (options.jobs points at once) or, under mpirun, over all
// ranks (jobs is then ignored: one point or replica per rank).
int run_sweep(const SweepSpec& spec, const SweepOptions& options);

// Exit code of a finished sweep from its rows.
int sweep_exit_code(const std::vector<PointOutcome>& rows);
// "restitution=0.3_seed=1: ok, T = 1.0012 +- 0.0120" (stderr line per point).
std::string point_line(const std::string& name, const PointOutcome& o, size_t done, size_t total);

}  // namespace grangas
