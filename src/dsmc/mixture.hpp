// dsmc/mixture.hpp — the species of a DSMC mixture: from the mixture's description (species
// sizes, masses, counts, pair restitutions, nu) to the solver's pair rule (Enskog rates with
// the BMCSL contact values chi_st, the reduced-mass rule with e_st), the species label of every
// particle, and the per-species moments measured at a data set (T_s, a2_s).
//
// Rates: one grain of s meets grains of t at n_t chi_st pi sigma_st^2 ⟨|g|⟩ (Enskog's
// homogeneous collision operator of a mixture; theory/mixture.hpp). The solver draws pairs
// uniformly at the majorant n pi max_st(chi_st sigma_st^2) g_max and accepts a pair with
// w_st |g| / g_max, so species t is met in proportion to its share of the group.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "dsmc/solver.hpp"
#include "io/config.hpp"
#include "theory/mixture.hpp"

namespace grangas::dsmc {

// A mixture as the DSMC takes it; an empty `species` is the one-species gas.
struct DsmcMixture {
  std::vector<std::string> names;
  std::vector<theory::MixtureSpecies> species;  // diameter, mass, fraction (= count / N)
  std::vector<uint32_t> counts;                 // N_s, summing to N
  std::vector<double> restitution;              // e_st, K x K symmetric
  bool empty() const { return species.empty(); }
  uint32_t size() const { return uint32_t(species.size()); }
};

// The mixture of a configuration's [[species]] and [[restitution_pairs]] (counts as
// resolved by parse_config, e_st by io/config_species' restitution_table); empty without.
DsmcMixture mixture_of(const Config& c);

// The theory's state of the mixture at volume fraction nu.
theory::MixtureState mixture_state(const DsmcMixture& m, double volume_fraction);

// The solver's constants: pair weights w_st = chi_st sigma_st^2 / max, the reduced-mass kick
// and loss factors, the masses. `rate_prefactor` gets n pi max(chi_st sigma_st^2).
SolverMixture solver_mixture(const theory::MixtureState& m, double& rate_prefactor);

// Species of particle i: the first N_0 are species 0, the next N_1 species 1, ...
std::vector<uint8_t> species_labels(const std::vector<uint32_t>& counts);
// Mass of every particle of those labels.
std::vector<double> particle_masses(const std::vector<uint8_t>& labels,
                                    const std::vector<theory::MixtureSpecies>& species);

// Per-species moments of one set of velocities, relative to the centre-of-mass velocity:
// T_s = m_s ⟨|v - V|^2⟩_s / 3 and a2_s = (3/5) ⟨|v - V|^4⟩_s / ⟨|v - V|^2⟩_s^2 - 1 (the
// fourth-moment Sonine coefficient of Eq. 20 in species s's own thermal units).
struct SpeciesMoments {
  std::vector<double> temperature, a2;
  std::vector<uint32_t> count;
};
SpeciesMoments species_moments(const std::vector<Vec3>& v, const std::vector<uint8_t>& species,
                               const std::vector<double>& mass);

}  // namespace grangas::dsmc
