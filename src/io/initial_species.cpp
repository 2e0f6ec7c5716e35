// io/initial_species.cpp — a system.initial file's species matched to the run's by name
// (initial_species.hpp).
#include "io/initial_species.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.hpp"
#include "io/error_text.hpp"

namespace grangas {

namespace {

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::vector<double> resolve_initial_species(InitialState& s, const FileSpecies& file,
                                            const RunSpecies& run) {
  auto fail = [&](const std::string& why) {
    throw InputError(fmt::format("system.initial '{}': {}", quote_value(s.path), why));
  };
  s.species.clear();
  const std::size_t n = s.pos.size();
  const std::size_t k = file.name.size();
  std::vector<char> used(k, 0);
  if (file.given) {
    if (file.of.size() != n) fail("its species do not cover every particle");
    for (uint8_t x : file.of) used[x] = 1;
  }
  // The file's own numbers first: a sphere of no size or no mass is refused whatever the run.
  for (std::size_t f = 0; f < k; ++f) {
    for (auto [what, x] : {std::pair{"diameter", file.diameter[f]}, {"mass", file.mass[f]}})
      if (!std::isnan(x) && !(std::isfinite(x) && x > 0))
        fail(fmt::format("its species '{}' has {} {} (must be finite and > 0)",
                         quote_value(file.name[f]), what, x));
  }
  std::vector<std::string> in_use;
  for (std::size_t f = 0; f < k; ++f)
    if (used[f]) in_use.push_back(file.name[f]);
  if (run.empty()) {
    // The one-species gas: one species (of any name) of diameter 1. Masses are only the
    // momenta's divisor here, as they were before files carried species.
    if (in_use.size() > 1)
      fail(fmt::format("holds {} species ({}); the configuration has no [[species]] to run them",
                       in_use.size(), quote_value(listed(in_use))));
    for (std::size_t f = 0; f < k; ++f)
      if (used[f] && !std::isnan(file.diameter[f]) && file.diameter[f] != 1.0)
        fail(
            fmt::format("its species '{}' has diameter {:.17g}; without [[species]] the "
                        "configuration's spheres have diameter 1",
                        quote_value(file.name[f]), file.diameter[f]));
    return {};
  }
  const std::size_t kr = run.name.size();
  std::vector<double> radius(n);
  if (!file.given) {
    if (kr > 1)
      fail(
          fmt::format("names no particle's species, and the configuration has {} [[species]] "
                      "({}): write them in the file (H5MD species, the extended-XYZ species "
                      "column)",
                      kr, quote_value(listed(run.name))));
    s.species.assign(n, 0);
    radius.assign(n, 0.5 * run.diameter[0]);
    return radius;
  }
  // File species -> run species, by name.
  std::vector<int> to_run(k, -1);
  for (std::size_t f = 0; f < k; ++f) {
    for (std::size_t r = 0; r < kr; ++r)
      if (file.name[f] == run.name[r]) to_run[f] = int(r);
    if (!used[f]) continue;
    if (to_run[f] < 0) {
      std::size_t first = 0;
      while (file.of[first] != f) ++first;
      fail(
          fmt::format("particle {} has species '{}', which is not one of the configuration's "
                      "[[species]] ({})",
                      first, quote_value(file.name[f]), quote_value(listed(run.name))));
    }
    const std::size_t r = std::size_t(to_run[f]);
    for (auto [what, x, want] : {std::tuple{"diameter", file.diameter[f], run.diameter[r]},
                                 {"mass", file.mass[f], run.mass[r]}})
      if (!std::isnan(x) && x != want)
        fail(fmt::format("its species '{}' has {} {:.17g}, but [[species]] '{}' has {:.17g}",
                         quote_value(file.name[f]), what, x, quote_value(run.name[r]), want));
  }
  s.species.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = std::size_t(to_run[file.of[i]]);
    s.species[i] = uint8_t(r);
    radius[i] = 0.5 * run.diameter[r];
  }
  return radius;
}

}  // namespace grangas
