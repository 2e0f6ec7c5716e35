// theory/mixture_report.hpp — the mixture theory of one state point as JSON (summary files,
// `grangas theory --json`) and as a table (`grangas theory --species ...`).
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "theory/mixture.hpp"

namespace grangas::theory {

// Keys: volume_fraction, species (per species: diameter, mass, fraction, number_density),
// chi (K x K, BMCSL), cooling.temperature_ratio (T_s/T of free cooling), cooling.cooling_rate
// (zeta_s = zeta at T = temperature), heated.temperature_ratio (null if every e = 1),
// heated.noise_strength (Eq. 3 F of the steady state at `temperature`), heated.collision_frequency
// (nu_st, K x K, at those temperatures), temperature. With `strength` (and no temperature) the
// temperature is the heated steady one of that F. Throws InputError on bad input.
nlohmann::json mixture_json(const MixtureState& m, std::optional<double> temperature = std::nullopt,
                            std::optional<double> strength = std::nullopt);
std::string mixture_text(const nlohmann::json& report);

}  // namespace grangas::theory
