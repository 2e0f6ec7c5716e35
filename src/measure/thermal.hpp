// measure/thermal.hpp — the per-data-set thermal state: mean velocity, granular temperature T
// (paper Eq. 6) and the scaled peculiar speeds c^2 = |v - ⟨v⟩|^2 / (2T) used by Eq. 17-22.
#pragma once
#include <vector>

#include "core/vec3.hpp"

namespace grangas::measure {

struct ThermalState {
  Vec3 mean_velocity;      // ⟨v⟩
  double temperature = 0;  // T = (1/3) ⟨|v - ⟨v⟩|^2⟩ (Eq. 6, divisor N as in an ensemble mean)
};

// Two-pass mean and variance (the second pass is about ⟨v⟩, so no cancellation).
ThermalState thermal_state(const std::vector<Vec3>& vel);

// c_i^2 = |v_i - ⟨v⟩|^2 / (2T) for every particle. With the divisor N in T this gives
// <c^2> = 3/2 exactly, hence a_1 = 0 to rounding (Eq. 19 note); a_1 checks this bookkeeping.
std::vector<double> scaled_speeds_squared(const std::vector<Vec3>& vel, const ThermalState& th);

}  // namespace grangas::measure
