// run/species_summary.cpp — the theory and the bookkeeping beside a mixture's measured species.
#include "run/species_summary.hpp"

#include "core/errors.hpp"
#include "io/config_species.hpp"
#include "run/mixture.hpp"
#include "theory/mixture.hpp"

namespace grangas {

namespace {

// The theory's ratios, or null where it has none (heated: no steady state when every e = 1).
template <class F>
nlohmann::json ratios_or_null(F f, size_t k) {
  try {
    return f();
  } catch (const InputError&) {
    return std::vector<nlohmann::json>(k, nullptr);
  }
}

}  // namespace

void add_species_summary(nlohmann::json& summary, const Config& c, const RunPlan& p,
                         double strength) {
  if (c.species.empty()) return;
  const theory::MixtureState m = mixture_state(c);
  const size_t k = c.species.size();
  const bool dissipates = dissipative(c);
  const nlohmann::json heated =
      ratios_or_null([&] { return nlohmann::json(theory::heated_temperature_ratios(m)); }, k);
  const nlohmann::json cooling = ratios_or_null(
      [&] {
        return nlohmann::json(dissipates ? theory::cooling_temperature_ratios(m)
                                         : std::vector<double>(k, 1.0));
      },
      k);
  const std::vector<double> chi = theory::bmcsl_contact_values(m);
  nlohmann::json& block = summary["species"];
  if (!block.is_object()) block = nlohmann::json::object();
  for (size_t s = 0; s < k; ++s) {
    const SpeciesConfig& sp = c.species[s];
    nlohmann::json& j = block[sp.name];
    j["diameter"] = sp.diameter;
    j["mass"] = sp.mass;
    j["count"] = sp.count;
    j["fraction"] = m.species[s].fraction;
    std::vector<double> chi_s(chi.begin() + std::ptrdiff_t(s * k),
                              chi.begin() + std::ptrdiff_t((s + 1) * k));
    // Garzo-Dufty in the Maxwellian approximation with BMCSL chi_st (docs/mixtures.md).
    j["theory"] = {{"temperature_ratio_heated", heated[s]},
                   {"temperature_ratio_cooling", cooling[s]},
                   {"temperature_ratio_plan", p.temperature_ratios.empty()
                                                  ? nlohmann::json(1.0)
                                                  : nlohmann::json(p.temperature_ratios[s])},
                   {"contact_values_bmcsl", chi_s}};
    // Each grain gains |xi|^2 / (2 m_s) per kick: 3 F / m_s per unit time on average (Eq. 3
    // convention), which its collisions dissipate again in the steady state.
    j["energy_injected_rate"] = 3.0 * strength / sp.mass;
    j["energy_units"] = "energy per grain of the species per unit time (expected from F)";
  }
}

}  // namespace grangas
