// run/mixture.hpp — a config's [[species]] as the engine, the theory and the samplers take
// them (docs/mixtures.md): the engine's Mixture, theory's MixtureState, each particle's
// species, and the lattice start at unequal diameters.
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "engine/species.hpp"
#include "io/config.hpp"
#include "io/initial_state_file.hpp"
#include "measure/species_sampling.hpp"
#include "theory/mixture.hpp"

namespace grangas {

// The engine's species model; empty without [[species]].
Mixture engine_mixture(const Config& c);

// Whether the plan of the one kind of sphere serves: no species, or every species of unit
// diameter and mass with one restitution for every pair (then tau, F and a2 are the
// monodisperse ones, with the Sonine correction of Eq. 12, and the run is that gas's bit for bit).
bool unit_species(const Config& c);

// The mixture as theory/mixture sees it (x_s = N_s / N, e_st, nu).
theory::MixtureState mixture_state(const Config& c);

// The species of particle id, for every id: N_s of species s, dealt over the ids in an order
// shuffled by `seed` (so that the lattice start does not put the species in slabs). Empty
// without species.
std::vector<uint8_t> species_of_ids(const Config& c, uint64_t seed);

// The species as the initial-state reader matches a file's to them (empty without species).
RunSpecies run_species(const Config& c);

// What the samplers split the particles by (empty without species).
measure::SpeciesSpec species_spec(const Config& c);

// Largest volume fraction of the lattice start: the fcc lattice of N sites holds spheres of the
// largest diameter without overlap while N pi sigma_max^3 / 6 <= 0.74 L^3, i.e.
// nu <= 0.74 <sigma^3> / sigma_max^3 (1 when no species).
double lattice_start_limit(const Config& c);
// Whether the lattice of engine/initial_state (N of the 4 m^3 fcc sites, cube side a = L / m,
// neighbours a / sqrt(2) apart) holds spheres of the largest diameter.
bool lattice_start_fits(const Config& c);

}  // namespace grangas
