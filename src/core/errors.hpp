// core/errors.hpp — the error types that the command line maps to exit codes.
#pragma once
#include <stdexcept>
#include <string>

namespace grangas {

// Bad user input (config key, value out of range, corrupt file): exit code 2,
// one line that names the key and the allowed range.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The dynamics cannot go on (inelastic collapse despite the guard): exit code 3,
// with what was measured so far kept.
struct CollapseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The disk is full (ENOSPC, EDQUOT): exit code 1 like any I/O failure, but nothing was damaged
// and the same command succeeds once there is room (a sweep keeps such a point pending).
struct NoSpaceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The event loop made no progress (the engine's watchdog: 2^24 events that did not move time):
// a damaged state that passed every check. A resumed run falls back to the previous
// checkpoint (run/run.cpp); what remains is bad input (exit code 2), or a bug (exit code 1).
struct StuckError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace grangas
