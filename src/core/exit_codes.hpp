// core/exit_codes.hpp — the exit codes of grangas, defined once (docs/config.md lists them).
//
// The CLI returns them, sweeps record them per point and MPI ranks pass them on; nothing else
// spells the numbers.
#pragma once

namespace grangas {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;       // unexpected error (bug, I/O failure)
inline constexpr int kExitInputError = 2;    // bad command line, config key or value
inline constexpr int kExitCollapse = 3;      // inelastic collapse despite the guard
inline constexpr int kExitSignalBase = 128;  // stopped by a signal: 128 + its number

// The exit code of a run stopped by `signal_number`: 130 for SIGINT, 143 for SIGTERM.
inline constexpr int interrupted_exit_code(int signal_number) {
  return kExitSignalBase + signal_number;
}
// The signal behind an exit code from interrupted_exit_code (0 if it is none).
inline constexpr int signal_of_exit_code(int code) {
  return code > kExitSignalBase ? code - kExitSignalBase : 0;
}

}  // namespace grangas
