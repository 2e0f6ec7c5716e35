// run/mixture.cpp — a config's species for the engine, the theory and the samplers.
#include "run/mixture.hpp"

#include <cmath>
#include <numeric>

#include "core/random.hpp"
#include "io/config_schema.hpp"
#include "io/config_species.hpp"

namespace grangas {

static_assert(config_schema::kMaxSpecies <= int64_t(kMaxSpecies),
              "the config allows more species than the engine holds");
static_assert(config_schema::kMaxSizeRatio == kMaxSizeRatio,
              "the config's size ratio is the engine's");

Mixture engine_mixture(const Config& c) {
  Mixture mx;
  for (const SpeciesConfig& s : c.species) mx.species.push_back({s.diameter, s.mass, s.name});
  mx.restitution = restitution_table(c);
  return mx;
}

bool unit_species(const Config& c) {
  for (const SpeciesConfig& s : c.species)
    if (s.diameter != 1 || s.mass != 1) return false;
  for (double e : restitution_table(c))
    if (e != c.system.restitution) return false;
  return true;
}

theory::MixtureState mixture_state(const Config& c) {
  theory::MixtureState m;
  for (const SpeciesConfig& s : c.species)
    m.species.push_back({s.diameter, s.mass, double(s.count) / double(c.system.n_particles)});
  m.restitution = restitution_table(c);
  m.volume_fraction = c.system.volume_fraction;
  return m;
}

std::vector<uint8_t> species_of_ids(const Config& c, uint64_t seed) {
  std::vector<uint8_t> of;
  if (c.species.empty()) return of;
  of.reserve(size_t(c.system.n_particles));
  for (size_t s = 0; s < c.species.size(); ++s)
    of.insert(of.end(), size_t(c.species[s].count), uint8_t(s));
  // Fisher-Yates, one counter-based draw per position: the same seed deals the same way.
  for (size_t i = of.size(); i > 1; --i) {
    RandomStream rng(seed, Stream::SpeciesPlacement, 0, uint32_t(i - 1));
    const size_t j = std::min(i - 1, size_t(rng.uniform() * double(i)));
    std::swap(of[i - 1], of[j]);
  }
  return of;
}

RunSpecies run_species(const Config& c) {
  RunSpecies r;
  for (const SpeciesConfig& s : c.species) {
    r.name.push_back(s.name);
    r.diameter.push_back(s.diameter);
    r.mass.push_back(s.mass);
  }
  return r;
}

measure::SpeciesSpec species_spec(const Config& c) {
  measure::SpeciesSpec spec;
  for (const SpeciesConfig& s : c.species) {
    spec.names.push_back(s.name);
    spec.mass.push_back(s.mass);
  }
  return spec;
}

double lattice_start_limit(const Config& c) {
  double s3 = 0, smax = 0;
  for (const SpeciesConfig& s : c.species) {
    s3 += double(s.count) * s.diameter * s.diameter * s.diameter;
    smax = std::max(smax, s.diameter);
  }
  if (c.species.empty()) return 1.0;
  return 0.74 * (s3 / double(c.system.n_particles)) / (smax * smax * smax);
}

bool lattice_start_fits(const Config& c) {
  double smax = 1;
  if (!c.species.empty()) smax = 0;
  for (const SpeciesConfig& s : c.species) smax = std::max(smax, s.diameter);
  const auto n = uint64_t(c.system.n_particles);
  uint64_t m = 1;
  while (4 * m * m * m < n) ++m;
  return c.system.box_length / double(m) / std::sqrt(2.0) >= smax;
}

}  // namespace grangas
