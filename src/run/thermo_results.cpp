// run/thermo_results.cpp — per-data-set thermodynamics into a ResultSet (see thermo_results.hpp).
#include "run/thermo_results.hpp"

#include <cmath>
#include <functional>
#include <string>

#include "measure/stats.hpp"

namespace grangas {

namespace {
measure::ResultCurve curve(const std::string& group, const std::string& name,
                           const std::string& axis, measure::Meta meta,
                           const std::vector<std::vector<double>>& rows) {
  measure::CurveStats st;
  for (const auto& r : rows) st.add(r);
  return {group, name, axis, std::move(meta), rows, st.mean(), st.std(), st.count()};
}
}  // namespace

void add_thermo_results(measure::ResultSet& rs, const std::vector<Thermo>& sets) {
  if (sets.empty()) return;
  struct Field {
    const char* name;
    measure::Meta meta;
    std::function<double(const Thermo&)> get;
  };
  // (The data-set times and snapshot temperatures are in the sampler's group data_sets.)
  const std::vector<Field> fields = {
      {"temperature",
       {"time-averaged temperature over the interval", "T", "Eq. 6"},
       [](const Thermo& t) { return t.mean_temperature; }},
      {"pressure",
       {"compressibility factor p/(nT) from the collisional virial", "1", ""},
       [](const Thermo& t) { return t.pressure; }},
      {"collision_frequency",
       {"collisions per particle per unit time", "1/time", ""},
       [](const Thermo& t) { return t.collision_frequency; }},
      {"collision_frequency_fast",
       {"collisions with g_n >= 1e-3 sqrt(T) per particle per unit time", "1/time", ""},
       [](const Thermo& t) { return t.collision_frequency_fast; }},
      {"injected_rate",
       {"energy injected per particle per unit time", "T/time", "Eq. 3"},
       [](const Thermo& t) { return t.injected_rate; }},
      {"dissipated_rate",
       {"energy dissipated per particle per unit time", "T/time", ""},
       [](const Thermo& t) { return t.dissipated_rate; }},
      {"momentum",
       {"|total momentum| at the data-set instant", "m sigma/time", ""},
       [](const Thermo& t) { return t.momentum; }},
      {"guarded_fraction",
       {"fraction of collisions made elastic by the guard", "1", ""},
       [](const Thermo& t) { return t.guarded_fraction; }},
      {"tc_fraction",
       {"fraction of collisions made elastic by the TC model", "1", ""},
       [](const Thermo& t) { return t.tc_fraction; }},
  };
  for (const Field& f : fields) {
    std::vector<std::vector<double>> rows;
    for (const Thermo& t : sets) rows.push_back({f.get(t)});
    rs.curves.push_back(curve("thermo", f.name, "", f.meta, rows));
  }
  // Lower edges of the decades of g_n / sqrt(T) (bin 0 starts at 0), docs/collapse.md.
  std::vector<double> lo(kSpeedBins, 0.0);
  for (int k = 1; k < kSpeedBins; ++k) lo[k] = std::pow(10.0, double(k - kSpeedBinOffset));
  rs.axes.push_back({"collapse",
                     "speed_lo",
                     lo,
                     {"lower edge of the decade of normal approach speed g_n", "sqrt(T)", ""}});
  std::vector<std::vector<double>> rows;
  for (const Thermo& t : sets) rows.emplace_back(t.approach_speed.begin(), t.approach_speed.end());
  rs.curves.push_back(curve("collapse", "approach_speed", "speed_lo",
                            {"collisions per decade of g_n / sqrt(T) in the interval", "1", ""},
                            rows));
}

}  // namespace grangas
