// io/protocol.hpp — what a run does (run.protocol, checked by the schema): the paper's steady
// state, or free cooling (docs/cooling.md). Code asks protocol_of() rather than comparing the
// string; the run driver's per-protocol parts are run/protocol.hpp.
#pragma once
#include "io/config.hpp"

namespace grangas {

enum class Protocol { Steady, Cooling };
Protocol protocol_of(const Config& c);

}  // namespace grangas
