// measure/blocking.hpp — the standard error of a mean over correlated data sets by the
// blocking analysis of Flyvbjerg & Petersen (J. Chem. Phys. 91, 461 (1989)).
//
// What it offers: blocking(x) -> mean, std over data sets (the paper's error bar, Sec. II),
// the standard error of the mean with its own uncertainty, the integrated autocorrelation
// time, and two flags: `correlated` (the plateau lies above the naive error, or the lag-1
// autocorrelation is significant) and `converged` (a plateau was seen at all). For short
// series the lag-1 (AR(1)) estimate backs up the plateau rule, which cannot see a correlation
// time of a few data sets in 50 of them. One implementation for MD, DSMC and pooled
// replicas; docs/measurements.md explains the choices.
#pragma once
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace grangas::measure {

struct Blocking {
  std::size_t n = 0;         // data sets used (finite entries)
  double mean = 0, std = 0;  // std: sample standard deviation over data sets (divisor n - 1)
  double se = 0;             // standard error of the mean at the chosen blocking level
  double se_err = 0;         // its uncertainty, se / sqrt(2 (n_blocks - 1))
  double se_naive = 0;       // std / sqrt(n), right for independent data sets only
  // Integrated autocorrelation time in data sets, tau_int = (se / se_naive)^2 / 2, so that
  // independent data sets have tau_int = 1/2 (se^2 = 2 tau_int std^2 / n).
  double tau_int = 0.5;
  int level = 0;                  // chosen level: blocks of 2^level data sets
  // Lag-1 autocorrelation of the data sets, bias-corrected (Kendall); where it is significant
  // the AR(1) correlation time it implies can raise se above the plateau's (blocking.cpp).
  double lag1 = 0;
  bool correlated = false;        // chosen level above 0, or lag1 significant: naive se too small
  bool converged = true;          // a plateau was reached before the blocks ran out
  std::vector<double> se_levels;  // the standard error at every level (blocks >= kMinBlocks)
};

// Fewest blocks a level may have and still count (its se has a 35 % uncertainty then).
inline constexpr std::size_t kMinBlocks = 4;

// Non-finite entries are dropped first. Fewer than 2 values: se = NaN, converged = false.
Blocking blocking(const std::vector<double>& x);

// A number for summary.json: NaN and infinities, which JSON cannot hold, become null.
nlohmann::json finite_or_null(double x);

// {"mean", "std", "se", "se_err", "tau_int", "lag1", "correlated", "converged"}; NaN -> null.
nlohmann::json blocking_json(const Blocking& b);

// One warning line for `name` when an entry written by blocking_json is correlated or not
// converged, else "".
std::string blocking_warning(const std::string& name, const nlohmann::json& entry);

// One console line "  LABEL   mean +- se (se; std s)EXTRA" of an entry written by blocking_json:
// the layout of `grangas run` and `grangas dsmc` summaries (missing numbers print as nan).
std::string blocking_line(const std::string& label, const nlohmann::json& entry,
                          const std::string& extra = "");

// Every blocking entry in a summary tree (objects with "se" and "converged"), by dotted name.
std::vector<std::string> blocking_warnings(const nlohmann::json& summary);

}  // namespace grangas::measure
