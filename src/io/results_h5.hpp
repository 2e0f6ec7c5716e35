// io/results_h5.hpp — writes results.h5: every curve of a measure::Sampler per data set with its
// mean / std / count over data sets, attributes naming the quantity, units and the paper's
// equation, the resolved configuration text, the summary JSON and the caller's extra scalars.
// The file appears atomically: it is written under a temporary name in the same directory,
// fsynced, then renamed over `path`.
//
// Layout, format_version 3 (docs/measurements.md):
//   /                       attrs: format, format_version, summary_json, paper
//   /config_toml            string dataset, the resolved TOML passed in by the caller
//   /run                    attrs: the extra scalars (integers as int64, numbers, strings)
//   /data_sets/data_set     int64 0..M-1, a dimension scale (the data set index)
//   /<group>/<axis>         1D axis datasets (c, k, r, ...), each a dimension scale
//   /<group>/<curve>/{per_set [M x n], mean, std, count [n]}: quantity, units, equation on each
//                           dataset; every axis tied to a dimension scale in the curve group
//                           itself (netCDF-4's rule, so xarray attaches them): data_set (or
//                           row) for per_set's rows, a copy of <axis> (or index) for the columns
//   /<group>/<scalar>       scalar datasets with the same attributes
// Integers (counts, N, k) are stored as int64.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "measure/result_set.hpp"

namespace grangas {

// `extra_scalars`: a flat JSON object (e.g. collision rate, wall time); nested values are stored
// as their JSON text. Throws std::runtime_error (HDF5 or file system) with `path` untouched.
void write_results_h5(const std::string& path, const measure::ResultSet& results,
                      const std::string& config_toml,
                      const nlohmann::json& extra_scalars = nlohmann::json::object());

}  // namespace grangas
