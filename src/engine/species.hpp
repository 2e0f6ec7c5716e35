// engine/species.hpp — the particle model of a mixture: per-species diameter and mass, and a
// restitution for every pair of species, kept off the engine's hot cache line.
//
// A particle's species is one byte in a side array ordered like the particles (Engine::
// species_), read only where a pair's contact distance, masses or restitution are needed.
// The tables here are tiny (K <= kMaxSpecies) and stay in L1. An empty Mixture is the
// monodisperse gas of sigma = m = 1 with the scalar restitution: the engine then runs its
// original code path, bit for bit and at its old speed.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace grangas {

inline constexpr uint32_t kMaxSpecies = 64;

struct SpeciesParams {
  double diameter = 1;  // sigma_s
  double mass = 1;      // m_s
  std::string name;     // the label the output files carry ("" = A, B, ...: core/snapshot.hpp)
};

struct Mixture {
  std::vector<SpeciesParams> species;  // K entries; empty = monodisperse (sigma = m = 1)
  // e_st, K x K row-major and symmetric; empty = EngineParams::restitution for every pair.
  std::vector<double> restitution;
  uint32_t size() const { return uint32_t(species.size()); }
  bool empty() const { return species.empty(); }
  double max_diameter() const {
    double s = 0;
    for (const auto& x : species) s = std::max(s, x.diameter);
    return species.empty() ? 1.0 : s;
  }
  double min_diameter() const {
    double s = species.empty() ? 1.0 : species[0].diameter;
    for (const auto& x : species) s = std::min(s, x.diameter);
    return s;
  }
};

// The grid has one cell width, at least the largest contact distance sigma_max: a prediction
// for a small sphere scans 27 such cells. Past this ratio a mixture dominated by small spheres
// would scan ~27 nu (sigma_max / sigma_min)^3 / nu_small partners per event (a thousand times
// the monodisperse work at ratio 10): the engine refuses it rather than crawl.
inline constexpr double kMaxSizeRatio = 10.0;

// The constants the pair code reads, derived once from a Mixture (engine.cpp, setup()).
// sigma_ij = r_i + r_j with r = sigma / 2 (exactly (sigma_i + sigma_j) / 2), and sigma2 is
// its square computed in that order: the batch's vector kernel forms (r_i + r_j)^2 from a
// per-particle radius and must reach the same bits.
struct PairTables {
  uint32_t k = 0;
  std::vector<double> radius, mass, inv_mass;  // per species
  std::vector<double> sigma, sigma2, e;        // per pair, k x k
  void build(const Mixture& mx, double default_e) {
    k = mx.size();
    radius.resize(k), mass.resize(k), inv_mass.resize(k);
    sigma.resize(size_t(k) * k), sigma2.resize(size_t(k) * k), e.resize(size_t(k) * k);
    for (uint32_t s = 0; s < k; ++s) {
      radius[s] = 0.5 * mx.species[s].diameter;
      mass[s] = mx.species[s].mass;
      inv_mass[s] = 1.0 / mass[s];
    }
    for (uint32_t s = 0; s < k; ++s)
      for (uint32_t t = 0; t < k; ++t) {
        const double st = radius[s] + radius[t];
        sigma[s * k + t] = st;
        sigma2[s * k + t] = st * st;
        e[s * k + t] = mx.restitution.empty() ? default_e : mx.restitution[s * k + t];
      }
  }
};

// Throws std::invalid_argument unless mx is a mixture the engine serves (the config reader
// gives the user's one-line errors first; this guards the library's own callers).
inline void check_mixture(const Mixture& mx) {
  if (mx.empty()) return;
  if (mx.size() > kMaxSpecies)
    throw std::invalid_argument("Engine: at most " + std::to_string(kMaxSpecies) + " species");
  for (const auto& s : mx.species)
    if (!(s.diameter > 0 && std::isfinite(s.diameter) && s.mass > 0 && std::isfinite(s.mass)))
      throw std::invalid_argument("Engine: species diameters and masses must be finite and > 0");
  if (mx.max_diameter() > kMaxSizeRatio * mx.min_diameter())
    throw std::invalid_argument("Engine: species size ratio above 10");
  const size_t k = mx.size();
  if (!mx.restitution.empty()) {
    if (mx.restitution.size() != k * k)
      throw std::invalid_argument("Engine: the pair restitution table must be K x K");
    for (size_t s = 0; s < k; ++s)
      for (size_t t = 0; t < k; ++t) {
        const double e = mx.restitution[s * k + t];
        if (!(e >= 0 && e <= 1) || e != mx.restitution[t * k + s])
          throw std::invalid_argument("Engine: pair restitution must be symmetric, in [0, 1]");
      }
  }
}

}  // namespace grangas
