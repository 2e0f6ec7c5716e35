// run/checkpoint_checks.hpp — a checkpoint that passed its checksum, checked for meaning.
//
// A checksum only says that the bytes are those written; a file written by a broken or
// hostile tool can carry a valid checksum over nonsense. So every value is checked against the
// run's configuration before a replica resumes from it: counts (particles, data sets, replica,
// seed), times and kick step in order, counters finite, non-decreasing and within what time,
// N and the energy allow (checkpoint_checks_counters.cpp), particles finite,
// inside the box and not overlapping (a cell grid: O(N)), the sampler state accepted by this
// configuration's sampler, the engine state decoding to exactly the stored particles. A file
// that fails is treated as damaged: the previous checkpoint is used (run/checkpoint.hpp).
#pragma once
#include <cstdint>

#include "io/config.hpp"
#include "run/plan.hpp"
#include "run/replica_state.hpp"

namespace grangas {

// Throws InputError("fails the meaning checks: ...") naming the first value that makes no
// sense; quotes at most ~80 characters of any stored text.
void check_checkpoint_meaning(const ReplicaState& s, const Config& config, const RunPlan& plan,
                              uint32_t replica);

// The part of those checks that holds every counter, energy and data-set record to the bounds
// the others imply (energy balance, collision and crossing bounds, records summing to the
// counters, the sampler's rows); called by check_checkpoint_meaning.
void check_checkpoint_counters(const ReplicaState& s, const Config& config, const RunPlan& plan);

}  // namespace grangas
