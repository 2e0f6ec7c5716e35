// theory/mixture_report.cpp — mixture_json / mixture_text (theory/mixture_report.hpp).
#include "theory/mixture_report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.hpp"

namespace grangas::theory {

nlohmann::json mixture_json(const MixtureState& m, std::optional<double> temperature,
                            std::optional<double> strength) {
  check_mixture(m);
  const size_t k = m.species.size();
  bool elastic = true;
  for (double e : m.restitution) elastic = elastic && e == 1;
  if (temperature && !(*temperature > 0 && std::isfinite(*temperature)))
    throw InputError(fmt::format("temperature T = {} must be a finite number > 0", *temperature));
  if (strength && !(*strength > 0 && std::isfinite(*strength)))
    throw InputError(fmt::format("noise strength F = {} must be a finite number > 0", *strength));
  if (strength && elastic)
    throw InputError("theory: an elastic mixture has no heated steady state");
  const double t = temperature ? *temperature : strength ? heated_temperature(m, *strength) : 1.0;
  nlohmann::json j;
  j["volume_fraction"] = m.volume_fraction;
  j["temperature"] = t;
  const auto n = number_densities(m);
  for (size_t s = 0; s < k; ++s)
    j["species"].push_back({{"diameter", m.species[s].diameter},
                            {"mass", m.species[s].mass},
                            {"fraction", m.species[s].fraction},
                            {"number_density", n[s]}});
  j["chi"] = bmcsl_contact_values(m);
  j["restitution"] = m.restitution;
  auto scaled = [&](const std::vector<double>& g) {
    std::vector<double> ts;
    for (double x : g) ts.push_back(x * t);
    return ts;
  };
  const auto cool = cooling_temperature_ratios(m);
  j["cooling"]["temperature_ratio"] = cool;
  j["cooling"]["cooling_rate"] = cooling_rates(m, scaled(cool));
  if (elastic) {
    j["heated"] = nullptr;
  } else {
    const auto heat = heated_temperature_ratios(m);
    j["heated"]["temperature_ratio"] = heat;
    j["heated"]["noise_strength"] = strength ? *strength : heated_strength(m, t);
    j["heated"]["cooling_rate"] = cooling_rates(m, scaled(heat));
    j["heated"]["collision_frequency"] = collision_frequencies(m, scaled(heat));
  }
  return j;
}

std::string mixture_text(const nlohmann::json& r) {
  std::string out = fmt::format(
      "mixture at nu = {:.6g}, T = {:.6g} (BMCSL chi, Maxwellian "
      "approximation, Garzo & Dufty 1999)\n",
      r["volume_fraction"].get<double>(), r["temperature"].get<double>());
  out += fmt::format("{:>8} {:>10} {:>10} {:>10} {:>14} {:>14} {:>14}\n", "species", "diameter",
                     "mass", "fraction", "T_s/T cooling", "zeta_s cooling", "T_s/T heated");
  const auto& sp = r["species"];
  for (size_t s = 0; s < sp.size(); ++s) {
    const std::string heated =
        r["heated"].is_null()
            ? "-"
            : fmt::format("{:.6g}", r["heated"]["temperature_ratio"][s].get<double>());
    out += fmt::format("{:>8} {:>10.6g} {:>10.6g} {:>10.6g} {:>14.6g} {:>14.6g} {:>14}\n", s,
                       sp[s]["diameter"].get<double>(), sp[s]["mass"].get<double>(),
                       sp[s]["fraction"].get<double>(),
                       r["cooling"]["temperature_ratio"][s].get<double>(),
                       r["cooling"]["cooling_rate"][s].get<double>(), heated);
  }
  if (!r["heated"].is_null())
    out += fmt::format("heated steady state: noise strength F (Eq. 3) = {:.6g} at T = {:.6g}\n",
                       r["heated"]["noise_strength"].get<double>(), r["temperature"].get<double>());
  return out;
}

}  // namespace grangas::theory
