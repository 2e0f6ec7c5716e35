// sweep/sweep_spec.hpp — a sweep file: a base run configuration and a grid of values.
//
//   [base.system]                 # any run config, nested as in a run's TOML
//   n_particles = 2000
//   [grid]                        # "table.key" = [values]; the grid is their product
//   "system.restitution" = [0.3, 0.8]
//   "run.seed" = [1, 2]
//
// Grid keys keep their order in the file; the first varies slowest. Each point is named by
// its values, "restitution=0.3_seed=1" (the full dotted key where two keys share a name),
// with characters other than letters, digits and ._+- replaced by '_'. Instead of a grid, a
// sweep may list its points by name, each with its own values (a set that is no product):
//
//   [points."e0.1_5nu0"]
//   "system.restitution" = 0.1
//   "run.seed" = 1
//
// The key `method` (a grid axis, method = ["md", "dsmc"], or a point's method = "dsmc")
// says what runs a point: the MD of `grangas run` (default) or the DSMC solver of
// `grangas dsmc`. Every point's configuration is parsed and checked here, so a bad sweep fails
// before anything runs.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "io/config.hpp"

namespace grangas {

// What runs a sweep point: the event-driven MD (`grangas run`) or the DSMC (`grangas dsmc`).
enum class Method { md, dsmc };

struct SweepPoint {
  std::string name;                 // directory name
  std::vector<std::string> values;  // one TOML value text per key ("" where a point sets none)
  Method method = Method::md;
  Config config;    // resolved
  double cost = 0;  // N x (equilibration + data sets x interval), per replica
};

struct SweepSpec {
  std::string text;                // the sweep file as given
  std::vector<std::string> keys;   // grid keys "table.key" (and "method"), in file order; for
                                   // listed points every key any point sets, in file order
  std::vector<SweepPoint> points;  // the grid's product, first key slowest, or the listed points
};

// Most points a sweep may have (a guard against typos that multiply out).
inline constexpr std::size_t kMaxSweepPoints = 10000;

// Throws InputError (one line: the key, or the point and the config's own message).
SweepSpec parse_sweep(const std::string& text, const std::string& source = "the sweep file");
SweepSpec load_sweep_file(const std::string& path);

}  // namespace grangas
