// core/wall_clock.hpp — wall-clock seconds since a steady_clock instant: the one helper the
// drivers (run, cooling, DSMC) use for checkpoint intervals, progress and run.log timings.
#pragma once
#include <chrono>

namespace grangas {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace grangas
