// run/species_summary.hpp — a mixture's `species` block of summary.json: beside each species'
// measured T_s, T_s / T, a_1..a_3 (the sampler's, measure/species_sampling.hpp) its diameter,
// mass and count, the theory's temperature ratios (theory/mixture.hpp: the heated balance and
// the homogeneous cooling state) and the energy the kicks inject per grain, 3 F / m_s.
#pragma once
#include <nlohmann/json.hpp>

#include "io/config.hpp"
#include "run/plan.hpp"

namespace grangas {

// Adds to summary["species"][name] (created when the sampler gave none); F the run's final
// noise strength (0 without forcing). Nothing without [[species]].
void add_species_summary(nlohmann::json& summary, const Config& c, const RunPlan& p,
                         double strength);

}  // namespace grangas
