// measure/species_sampling.cpp — per-species T_s, T_s/T, a_1..a_3 and f_s(c) of one data set.
#include "measure/species_sampling.hpp"

#include <stdexcept>

#include "measure/sonine.hpp"

namespace grangas::measure {

SpeciesRow species_row(const Snapshot& snap, const SpeciesSpec& spec, const SpeedBins& bins) {
  const std::size_t n = snap.vel.size(), k = spec.size();
  const std::vector<uint8_t>& of = snap.species;
  if (of.size() != n) throw std::invalid_argument("sampler: a snapshot without species");
  for (uint8_t s : of)
    if (s >= k) throw std::invalid_argument("sampler: a particle of an unknown species");
  // Centre-of-mass velocity: the frame in which the mixture's momentum is zero.
  Vec3 p{0, 0, 0};
  double m_total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    p += spec.mass[of[i]] * snap.vel[i];
    m_total += spec.mass[of[i]];
  }
  const Vec3 u = (1.0 / m_total) * p;
  std::vector<double> sum2(k, 0.0), count(k, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    sum2[of[i]] += norm2(snap.vel[i] - u);
    count[of[i]] += 1;
  }
  SpeciesRow row;
  row.values.assign(k * kSpeciesValues, 0.0);
  row.f.assign(k * bins.n, 0.0);
  std::vector<double> temp(k);
  double t_mix = 0;
  for (std::size_t s = 0; s < k; ++s) {
    temp[s] = count[s] > 0 ? spec.mass[s] * sum2[s] / (3.0 * count[s]) : 0.0;
    t_mix += count[s] * temp[s];
  }
  t_mix /= double(n);
  std::vector<std::vector<double>> c2(k);
  for (std::size_t s = 0; s < k; ++s) c2[s].reserve(std::size_t(count[s]));
  for (std::size_t i = 0; i < n; ++i) {
    const uint8_t s = of[i];
    c2[s].push_back(spec.mass[s] * norm2(snap.vel[i] - u) / (2.0 * temp[s]));
  }
  for (std::size_t s = 0; s < k; ++s) {
    double* v = &row.values[s * kSpeciesValues];
    v[kSpeciesT] = temp[s];
    v[kSpeciesRatio] = temp[s] / t_mix;
    if (c2[s].empty() || !(temp[s] > 0)) {
      v[kSpeciesA1] = v[kSpeciesA2] = v[kSpeciesA3] = std::nan("");
      continue;
    }
    const SonineEstimate se = sonine_coefficients(c2[s], 3);
    v[kSpeciesA1] = se.orthogonality[0];
    v[kSpeciesA2] = se.orthogonality[1];
    v[kSpeciesA3] = se.orthogonality[2];
    const SpeedCurves sc = speed_curves(histogram_speeds(c2[s], bins), bins);
    std::copy(sc.f.begin(), sc.f.end(), row.f.begin() + std::ptrdiff_t(s * bins.n));
  }
  return row;
}

}  // namespace grangas::measure
