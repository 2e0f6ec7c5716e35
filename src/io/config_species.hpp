// io/config_species.hpp — the coupled checks and the resolution of a mixture's [[species]] and
// [[restitution_pairs]] (docs/mixtures.md). Single-key ranges are the schema's
// (io/config_schema.hpp); what couples keys is here. Internal to grangas_io, except
// restitution_table, which the run plan and the theory read.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "io/config.hpp"
#include "io/config_tables.hpp"

namespace grangas {

// e_st of every pair of species, K x K row-major and symmetric: a [[restitution_pairs]] entry,
// else system.restitution. Empty without species.
std::vector<double> restitution_table(const Config& c);

// Whether some collision dissipates: system.restitution < 1 without species, else some e_st < 1.
bool dissipative(const Config& c);

namespace config_detail {

// What the species fix before N, nu and L are resolved.
struct SpeciesTrio {
  std::optional<int64_t> n_particles;  // the sum of the counts, when counts are given
  double sigma3 = 1;                   // <sigma^3> = sum_s x_s sigma_s^3 (1 without species)
};

// Checks names, counts/fractions, the size ratio and the pairs (each refusal one line naming
// the key); `n_given` is system.n_particles when the document gave it. With fractions and a
// given N the counts are resolved here, so <sigma^3> is that of the counts run.
SpeciesTrio check_species(Config& c, std::optional<int64_t> n_given);

// After N is known: fractions become counts (largest remainders, each species >= 1 particle),
// and the box must be at least kMinBoxLength largest diameters.
void resolve_species(Config& c);

// With system.initial: each species' count is the file's (a given count must agree).
void resolve_initial_species(Config& c, const std::vector<uint8_t>& of_id);

}  // namespace config_detail

}  // namespace grangas
