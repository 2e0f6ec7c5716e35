// run/thermo_results.hpp — the run's per-data-set thermodynamics (temperature, pressure,
// collision frequencies, energy rates, collapse counters) as results.h5 curves, so that a user
// can check that a run was steady; see docs/measurements.md for the layout.
#pragma once
#include <vector>

#include "measure/result_set.hpp"
#include "run/thermo.hpp"

namespace grangas {

// Appends group "thermo" (one [M x 1] curve per observable) and group "collapse" (the
// approach-speed histogram per data set, axis speed_lo) to `rs`.
void add_thermo_results(measure::ResultSet& rs, const std::vector<Thermo>& sets);

}  // namespace grangas
