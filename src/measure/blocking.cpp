// measure/blocking.cpp — Flyvbjerg-Petersen blocking (see blocking.hpp).
#include "measure/blocking.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace grangas::measure {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxLag1 = 0.99;  // tau_int <= 99.5 data sets from the lag-1 estimate

struct Level {
  double se, err;
  std::size_t blocks;
};

// Standard error of the mean of y (treated as independent) and its uncertainty (FP Eq. 28).
Level level_of(const std::vector<double>& y) {
  const std::size_t m = y.size();
  double mean = 0;
  for (double v : y) mean += v;
  mean /= double(m);
  double c0 = 0;
  for (double v : y) c0 += (v - mean) * (v - mean);
  c0 /= double(m);
  const double se = std::sqrt(c0 / double(m - 1));
  return {se, se / std::sqrt(2.0 * double(m - 1)), m};
}

// Short series (the paper's M = 50): blocks of a few data sets leave too few blocks for the
// plateau rule to see a correlation time of a few sets (AR(1) with tau_int = 2 at n = 50: it
// reports 0.55 on average, the se low by half). So the lag-1 autocorrelation r is estimated
// too, with Kendall's bias correction r + (1 + 3r)/n; when that is significant (above
// 2/sqrt(n), Bartlett: 2 % false alarms for independent sets) and the largest blocks are
// shorter than 8 times the AR(1) value tau = (1 + r)/(2 (1 - r)) (so that the plateau rule
// cannot have resolved it), that tau raises se where it exceeds the plateau's. Long series
// keep the plateau rule's model-free answer; `converged` stays its verdict in every case.
void ar1_check(const std::vector<double>& y, double largest_block, Blocking& b) {
  const std::size_t n = y.size();
  double c0 = 0, c1 = 0;
  for (std::size_t i = 0; i < n; ++i) c0 += y[i] * y[i];
  for (std::size_t i = 0; i + 1 < n; ++i) c1 += y[i] * y[i + 1];
  if (!(c0 > 0)) return;
  const double r = c1 / c0;
  b.lag1 = std::min(r + (1.0 + 3.0 * r) / double(n), kMaxLag1);
  if (!(b.lag1 > 2.0 / std::sqrt(double(n)))) return;
  const double tau = (1.0 + b.lag1) / (2.0 * (1.0 - b.lag1));
  if (largest_block >= 8.0 * tau) return;
  b.correlated = true;
  const double se = b.se_naive * std::sqrt(2.0 * tau);
  if (se > b.se) {
    b.se = se;
    // From var(r) = (1 - r^2)/n: the relative error of sqrt(tau) is 1/sqrt(n (1 - r^2)).
    b.se_err = se / std::sqrt(double(n) * (1.0 - b.lag1 * b.lag1));
  }
}
}  // namespace

Blocking blocking(const std::vector<double>& x) {
  Blocking b;
  std::vector<double> y;
  for (double v : x)
    if (std::isfinite(v)) y.push_back(v);
  b.n = y.size();
  if (b.n < 2) {
    b.mean = b.n ? y[0] : kNaN;
    b.std = b.se = b.se_err = b.se_naive = b.tau_int = b.lag1 = kNaN;
    b.converged = false;
    return b;
  }
  for (double v : y) b.mean += v;
  b.mean /= double(b.n);
  double s = 0;
  for (double v : y) s += (v - b.mean) * (v - b.mean);
  b.std = std::sqrt(s / double(b.n - 1));
  b.se_naive = b.std / std::sqrt(double(b.n));
  std::vector<double> centred(y);  // for the lag-1 check: the blocking below overwrites y
  for (double& v : centred) v -= b.mean;

  // Level l averages pairs of level l - 1 (an odd last value is dropped), FP Eq. 20.
  std::vector<Level> levels;
  for (;;) {
    levels.push_back(level_of(y));
    if (y.size() / 2 < kMinBlocks) break;
    std::vector<double> z(y.size() / 2);
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = 0.5 * (y[2 * i] + y[2 * i + 1]);
    y.swap(z);
  }
  for (const Level& l : levels) b.se_levels.push_back(l.se);

  // The plateau starts at the first level that no later level exceeds by more than twice
  // the later level's own uncertainty (se grows with the block size until blocks are longer
  // than the correlation time, then stays within its errors, FP Sec. III).
  const int top = int(levels.size()) - 1;
  int chosen = top;
  for (int l = 0; l <= top; ++l) {
    bool plateau = true;
    for (int k = l + 1; k <= top && plateau; ++k)
      plateau = levels[size_t(k)].se <= levels[size_t(l)].se + 2.0 * levels[size_t(k)].err;
    if (plateau) {
      chosen = l;
      break;
    }
  }
  // A plateau needs a later level to confirm it; with a single level (n < 2 kMinBlocks)
  // nothing can be said about correlations and the naive error is all there is.
  b.level = chosen;
  b.converged = chosen < top;
  b.correlated = chosen > 0;
  b.se = levels[size_t(chosen)].se;
  b.se_err = levels[size_t(chosen)].err;
  ar1_check(centred, std::ldexp(1.0, top), b);
  b.tau_int = b.se_naive > 0 ? 0.5 * (b.se / b.se_naive) * (b.se / b.se_naive) : 0.5;
  return b;
}

nlohmann::json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
}

nlohmann::json blocking_json(const Blocking& b) {
  return {{"mean", finite_or_null(b.mean)},
          {"std", finite_or_null(b.std)},
          {"se", finite_or_null(b.se)},
          {"se_err", finite_or_null(b.se_err)},
          {"tau_int", finite_or_null(b.tau_int)},
          {"lag1", finite_or_null(b.lag1)},
          {"correlated", b.correlated},
          {"converged", b.converged}};
}

std::string blocking_warning(const std::string& name, const nlohmann::json& e) {
  auto get = [&](const char* k) {
    return e.contains(k) && e[k].is_number() ? e[k].get<double>() : kNaN;
  };
  const double se = get("se"), tau = get("tau_int");
  if (!std::isfinite(se)) return {};
  if (!e.value("converged", true))
    return fmt::format(
        "warning: {}: the blocking analysis found no plateau (se = {:.3g} at the last level, "
        "tau_int >= {:.2g} data sets): the standard error is a lower bound",
        name, se, tau);
  if (e.value("correlated", false))
    return fmt::format(
        "warning: {}: data sets are correlated (tau_int = {:.2g} data sets): the standard error "
        "{:.3g} is {:.2g} times std/sqrt(M)",
        name, tau, se, std::sqrt(2.0 * tau));
  return {};
}

std::string blocking_line(const std::string& label, const nlohmann::json& e,
                          const std::string& extra) {
  auto val = [&](const char* k) {
    return e.contains(k) && e[k].is_number() ? e[k].get<double>() : kNaN;
  };
  return fmt::format("  {:<20} {:.5f} +- {:.5f} (se; std {:.5f}){}\n", label, val("mean"),
                     val("se"), val("std"), extra);
}

namespace {
void walk(const nlohmann::json& j, const std::string& name, std::vector<std::string>& out) {
  if (!j.is_object()) return;
  if (j.contains("se") && j.contains("converged")) {
    const std::string w = blocking_warning(name, j);
    if (!w.empty()) out.push_back(w);
  }
  for (const auto& [k, v] : j.items()) walk(v, name.empty() ? k : name + "." + k, out);
}
}  // namespace

std::vector<std::string> blocking_warnings(const nlohmann::json& summary) {
  std::vector<std::string> out;
  walk(summary, "", out);
  return out;
}

}  // namespace grangas::measure
