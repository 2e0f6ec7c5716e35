// run/equilibrate.hpp — the paper's protocol before measuring (Sec. II): heat from the
// lattice, let the transient decay, refine F towards the target T, check the drift.
//
// The protocol runs stage by stage (equilibrate_stage) so that a run can checkpoint between
// stages: every stage ends with the engine synchronised, and EquilibrationState is all that
// the next stage needs.
#pragma once
#include <functional>
#include <string>

#include "engine/engine.hpp"
#include "run/plan.hpp"

namespace grangas {

struct EquilibrationResult {
  double strength = 0;     // F held fixed from here on
  double temperature = 0;  // T over the last half stage
  double drift = 0;        // |T2 - T1| / T between the halves of the last stage
  double drift_allowed = 0;
  bool steady = false;
  int stages = 0;
};

// Where the protocol stands: between two stages, or inside one that was interrupted (a
// checkpoint or stop at any wall-clock moment), with the counters its halves started from.
struct EquilibrationState {
  EquilibrationResult result;  // result.stages = stages done so far
  bool done = false;
  bool in_stage = false, first_half_done = false;
  double stage_t0 = 0;  // the stage's start time
  EngineStats a, b;     // counters at the start of the stage and of its second half
};

// The state before the first stage (F from the plan).
EquilibrationState start_equilibration(const RunPlan& plan, double drift_tolerance);

// Runs one stage of run.equilibration / 5 collisions per particle; while refining, after each
// stage but the last, F <- F (T_target / T)^(3/2) (steady T scales as F^(2/3)). Extra stages
// (at most 5) are added while the last one still drifts. Sets state.done after the last stage.
// Returns false if `interrupt` stopped the engine inside the stage (state says where; call
// again to continue); the stage's targets are absolute times, so a resumed stage is the same.
bool equilibrate_stage(Engine& eng, const RunPlan& plan, EquilibrationState& state,
                       const std::function<void(const std::string&)>& log,
                       const Engine::Interrupt& interrupt = {});

// All stages in one call; progress gets the fraction of the five planned stages done.
EquilibrationResult equilibrate(Engine& eng, const RunPlan& plan, double drift_tolerance,
                                const std::function<void(const std::string&)>& log,
                                const std::function<void(double)>& progress);

}  // namespace grangas
