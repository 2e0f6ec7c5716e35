// dsmc/mixture.cpp — a DSMC mixture's pair rule, labels and per-species moments (mixture.hpp).
#include "dsmc/mixture.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "io/config_species.hpp"

namespace grangas::dsmc {

DsmcMixture mixture_of(const Config& c) {
  DsmcMixture m;
  if (c.species.empty()) return m;
  const double n = double(c.system.n_particles);
  for (const SpeciesConfig& s : c.species) {
    m.names.push_back(s.name);
    m.species.push_back({s.diameter, s.mass, double(s.count) / n});
    m.counts.push_back(uint32_t(s.count));
  }
  m.restitution = restitution_table(c);
  return m;
}

theory::MixtureState mixture_state(const DsmcMixture& m, double volume_fraction) {
  theory::MixtureState s;
  s.species = m.species;
  s.restitution = m.restitution;
  s.volume_fraction = volume_fraction;
  return s;
}

SolverMixture solver_mixture(const theory::MixtureState& m, double& rate_prefactor) {
  const uint32_t k = uint32_t(m.species.size());
  const std::vector<double> chi = theory::bmcsl_contact_values(m),
                            n_s = theory::number_densities(m);
  SolverMixture out;
  out.pairs.k = k;
  out.pairs.weight.resize(size_t(k) * k);
  out.pairs.kick.resize(size_t(k) * k);
  out.pairs.loss.resize(size_t(k) * k);
  double w_max = 0, n = 0;
  for (double x : n_s) n += x;
  for (uint32_t s = 0; s < k; ++s)
    for (uint32_t t = 0; t < k; ++t) {
      const double sig = 0.5 * (m.species[s].diameter + m.species[t].diameter);
      w_max = std::max(w_max, chi[s * k + t] * sig * sig);
    }
  for (uint32_t s = 0; s < k; ++s) {
    out.mass.push_back(m.species[s].mass);
    out.inv_mass.push_back(1.0 / m.species[s].mass);
    for (uint32_t t = 0; t < k; ++t) {
      const double ms = m.species[s].mass, mt = m.species[t].mass, e = m.restitution[s * k + t];
      const double sig = 0.5 * (m.species[s].diameter + m.species[t].diameter);
      out.pairs.weight[s * k + t] = chi[s * k + t] * sig * sig / w_max;
      out.pairs.kick[s * k + t] = (1.0 + e) * (mt / (ms + mt));
      out.pairs.loss[s * k + t] = 0.5 * (1.0 - e * e) * (ms * mt / (ms + mt));
    }
  }
  rate_prefactor = n * w_max * std::numbers::pi;
  return out;
}

std::vector<uint8_t> species_labels(const std::vector<uint32_t>& counts) {
  if (counts.size() > 256) throw std::invalid_argument("DSMC: at most 256 species");
  std::vector<uint8_t> out;
  for (size_t s = 0; s < counts.size(); ++s) out.insert(out.end(), counts[s], uint8_t(s));
  return out;
}

std::vector<double> particle_masses(const std::vector<uint8_t>& labels,
                                    const std::vector<theory::MixtureSpecies>& species) {
  std::vector<double> out;
  out.reserve(labels.size());
  for (uint8_t s : labels) out.push_back(species.at(s).mass);
  return out;
}

SpeciesMoments species_moments(const std::vector<Vec3>& v, const std::vector<uint8_t>& species,
                               const std::vector<double>& mass) {
  if (species.size() != v.size()) throw std::invalid_argument("species_moments: one label each");
  const size_t k = mass.size();
  Vec3 p{0, 0, 0};
  double total = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    p += mass.at(species[i]) * v[i];
    total += mass[species[i]];
  }
  const Vec3 cm = (1.0 / total) * p;
  std::vector<double> s2(k, 0.0), s4(k, 0.0);
  SpeciesMoments out;
  out.count.assign(k, 0);
  for (size_t i = 0; i < v.size(); ++i) {
    const double c2 = norm2(v[i] - cm);
    s2[species[i]] += c2;
    s4[species[i]] += c2 * c2;
    ++out.count[species[i]];
  }
  for (size_t s = 0; s < k; ++s) {
    const double n = out.count[s];
    const double m2 = s2[s] / n, m4 = s4[s] / n;
    out.temperature.push_back(n > 0 ? mass[s] * m2 / 3.0 : 0.0);
    out.a2.push_back(n > 0 ? 0.6 * m4 / (m2 * m2) - 1.0 : 0.0);
  }
  return out;
}

}  // namespace grangas::dsmc
