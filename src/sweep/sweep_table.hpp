// sweep/sweep_table.hpp — the sweep table: one row per point (in grid order, whatever the
// order the points finished in) with its grid values, status, exit code, error and every
// number of its summary.json flattened to dotted names ("temperature.mean",
// "sonine.a2.mean"), leaving out wall-clock fields so that the table of a sweep does not
// depend on how or where it ran. Written as sweep.csv and sweep.h5, each atomically.
//
// sweep.h5: /point, /status, /error (strings), /exit_code (int64), /grid/<key> (strings: the TOML
// value), /values/<column> (float64, NaN where a point has no such number); root attribute
// sweep_toml (the sweep file) and format = "grangas-sweep", format_version = 2 (an integer).
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sweep/point_run.hpp"
#include "sweep/sweep_spec.hpp"

namespace grangas {

// The flattened numbers of a summary (wall-clock fields left out).
std::map<std::string, double> summary_numbers(const nlohmann::json& summary);

// The CSV text of the table (exposed for tests).
std::string sweep_csv(const SweepSpec& spec, const std::vector<PointOutcome>& rows);

void write_sweep_table(const std::filesystem::path& dir, const SweepSpec& spec,
                       const std::vector<PointOutcome>& rows);

}  // namespace grangas
