// run/plan_checks.hpp — what a run may ask for at all: the one validation of a run's plan,
// used by `grangas run` (and --resume), `grangas run --dry-run`, every point of a sweep and
// Python's run, so that all of them refuse the same configs with the same one-line message.
//
// Two levels. check_numbers() (called by make_plan, so also by grangas.Engine and
// grangas.plan) bounds what the engine cannot compute: a volume fraction too dilute for the
// cell list, a noise strength whose steady temperature leaves the numeric range, a run longer
// than the double-precision clock resolves, plan numbers that are not normal doubles.
// check_run() adds what a *run* cannot do although an engine could: a steady state that
// cannot hold (no heating with e < 1, heating with e = 1), an initial state far hotter than the
// collapse detector tolerates, and a plan that does not fit in memory (run/memory_estimate.hpp).
#pragma once
#include <cstdint>

#include "io/config.hpp"
#include "run/plan.hpp"

namespace grangas {

// Smallest system.volume_fraction of the event-driven engine (derivation in plan_checks.cpp).
inline constexpr double kMinEngineVolumeFraction = 1e-7;
// Largest speed of an initial state, in units of the plan's thermal speed sqrt(T).
inline constexpr double kMaxInitialSpeed = 1e6;
// Most mean collision times one engine clock can resolve collisions over, for N particles:
// 2^52 x 1e-4 / N (derivation in plan_checks.cpp).
double clock_limit(uint64_t n_particles);

// Throws InputError when the config asks for numbers the engine cannot compute (make_plan).
void check_config_numbers(const Config& c);
// Throws InputError when a number of the finished plan is not a normal finite double.
void check_plan_numbers(const RunPlan& p);

// What checking a run costs: read system.initial again, estimate the memory.
struct RunCheckOptions {
  unsigned replicas_at_once = 1;  // replicas run at the same time in this process
  unsigned engine_threads = 1;    // threads of each replica's engine
  bool memory = true;             // compare the estimate with this machine's memory
};
// Throws InputError for a run that cannot do what it promises (see the header's comment).
void check_run(const Config& c, const RunPlan& p, const RunCheckOptions& options);

// The one validation of a run: make_plan (and its checks), then check_run. Returns the plan.
RunPlan validate_run(const Config& c, const RunCheckOptions& options);

// The replicas a run on `threads` threads (0 = all cores) runs at once, and each one's engine
// threads, as run/run.cpp shares the cores out.
RunCheckOptions run_check_options(const Config& c, int threads, int engine_threads);

// Python's Engine.advance_to(t): t must be finite, not before `now`, and within the clock
// limit of the engine's N (in units of its collision time tau). Throws InputError naming t.
void check_advance_target(double now, double t, double collision_time, uint64_t n_particles);

}  // namespace grangas
