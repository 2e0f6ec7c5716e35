// io/final_state.hpp — final.h5: the last state of a run as a one-frame H5MD file (the layout of
// io/h5md.hpp), built in memory and written atomically (temporary, fsync, rename), so that any run
// can seed the next one through system.initial = "DIR/final.h5".
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/snapshot.hpp"

namespace grangas {

// Writes `dir`/final.h5 from the snapshot (any particle order; stored in id order) with the
// run's resolved configuration in /parameters/config_toml. Throws std::runtime_error on I/O.
void write_final_state(const std::filesystem::path& dir, const Snapshot& snap,
                       const std::string& config_toml, int64_t step = 0);

}  // namespace grangas
