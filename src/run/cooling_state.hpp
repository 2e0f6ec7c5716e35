// run/cooling_state.hpp — what a cooling replica's checkpoint holds beyond the engine part of
// ReplicaState (run/replica_state.hpp, field protocol_state): the temperature at the start
// of cooling (it fixes the engine parameters and Haff's law) and the samples taken so far,
// every double as its IEEE-754 bits (run/cooling.hpp, docs/restart.md).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "run/cooling.hpp"

namespace grangas {

struct CoolingProgress {
  double t_start = 0;  // T at the start of cooling (0: still in the elastic equilibration)
  std::vector<CoolingPoint> pts;
};

std::string encode_cooling_progress(const CoolingProgress& p);
// Throws codec::DecodeError on truncated or malformed bytes, or more than max_points samples.
CoolingProgress decode_cooling_progress(std::string_view bytes, size_t max_points);

}  // namespace grangas
