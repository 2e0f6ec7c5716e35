// run/extend.hpp — `grangas run --resume DIR --set run.data_sets=M`: more data sets for a
// finished or stopped run. Only keys that cannot change what was already measured may change:
// run.data_sets (not below its present value) and the [output] intervals; any other key is
// refused by name. Replicas are handled: replica k then measures replica_data_sets(M, k, R)
// data sets, the same split as a run that asked for M from the start, and each continues from
// its final checkpoint, so the pooled result equals that run bit for bit (docs/restart.md).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "run/replica_state.hpp"

namespace grangas {

// DIR/config.toml with the overrides applied and checked against the rules above (InputError
// naming the key otherwise). Nothing is written.
Config extended_config(const std::filesystem::path& dir, const std::vector<std::string>& overrides);

// Brings a replica's checkpointed state to `config` (its data-set count may have grown):
// updates data_sets and config_toml and reopens a finished replica that now has data sets to
// measure. InputError if the replica measured more data sets than `config` gives it, or
// ended in a collapse and would have to continue.
void extend_replica_state(ReplicaState& st, const Config& config);

}  // namespace grangas
