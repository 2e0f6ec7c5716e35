// measure/sampler_state.cpp — Sampler::state / restore / merge: the accumulated state out and
// back in by replaying per-data-set rows (see sampler_state.hpp).
#include "measure/sampler_state.hpp"

#include <array>
#include <stdexcept>

namespace grangas::measure {

// The curves of a Sampler in the fixed order of SamplerState::curves (one list, used by all
// three functions below, so that they cannot disagree).
#define GRANGAS_SAMPLER_CURVES                                                                  \
  &time_, &temperature_, &n_particles_, &f_, &g_, &f_tilde_, &son_orth_, &son_rec_, &son_hist_, \
      &par_, &gr_, &pre_, &post_, &pre_fraction_, &contact_set_

// A mixture's sampler appends its two species curves (values and f_s) after the fixed ones,
// so the state of the one-species gas is what it was.
SamplerState Sampler::state() const {
  SamplerState s;
  const std::array<const CurveStats*, kSamplerCurves> curves = {GRANGAS_SAMPLER_CURVES};
  for (const CurveStats* c : curves) s.curves.push_back(c->per_set());
  if (!species_.empty()) {
    s.curves.push_back(species_values_.per_set());
    s.curves.push_back(species_f_.per_set());
  }
  s.pooled_counts = pooled_counts_;
  s.pooled_total = pooled_total_;
  return s;
}

void Sampler::restore(const SamplerState& s) {
  const std::size_t extra = species_.empty() ? 0 : 2;
  if (s.curves.size() != kSamplerCurves + extra || s.pooled_counts.size() != pooled_counts_.size())
    throw std::invalid_argument("sampler state: curve count or speed bins differ from the config");
  const std::array<CurveStats*, kSamplerCurves> curves = {GRANGAS_SAMPLER_CURVES};
  const std::size_t sets = s.curves[0].size();
  for (std::size_t k = 0; k < kSamplerCurves; ++k) {
    // The correlation curves are empty without correlations; all others have one row per set.
    const bool corr_curve = k >= 9;
    const std::size_t want = corr_curve && !corr_ ? 0 : sets;
    if (s.curves[k].size() != want)
      throw std::invalid_argument("sampler state: curves hold different numbers of data sets");
    CurveStats fresh;
    for (const std::vector<double>& row : s.curves[k]) fresh.add(row);
    *curves[k] = std::move(fresh);
  }
  CurveStats* species_curves[2] = {&species_values_, &species_f_};
  for (std::size_t k = 0; k < extra; ++k) {
    if (s.curves[kSamplerCurves + k].size() != sets)
      throw std::invalid_argument("sampler state: curves hold different numbers of data sets");
    CurveStats fresh;
    for (const std::vector<double>& row : s.curves[kSamplerCurves + k]) fresh.add(row);
    *species_curves[k] = std::move(fresh);
  }
  pooled_counts_ = s.pooled_counts;
  pooled_total_ = s.pooled_total;
}

void Sampler::merge(const Sampler& other) {
  if (other.pooled_counts_.size() != pooled_counts_.size() || bool(other.corr_) != bool(corr_) ||
      other.species_.size() != species_.size())
    throw std::invalid_argument("sampler merge: samplers of different configurations");
  const SamplerState o = other.state();
  const std::array<CurveStats*, kSamplerCurves> curves = {GRANGAS_SAMPLER_CURVES};
  for (std::size_t k = 0; k < kSamplerCurves; ++k)
    for (const std::vector<double>& row : o.curves[k]) curves[k]->add(row);
  CurveStats* species_curves[2] = {&species_values_, &species_f_};
  for (std::size_t k = kSamplerCurves; k < o.curves.size(); ++k)
    for (const std::vector<double>& row : o.curves[k]) species_curves[k - kSamplerCurves]->add(row);
  for (std::size_t b = 0; b < pooled_counts_.size(); ++b) pooled_counts_[b] += o.pooled_counts[b];
  pooled_total_ += o.pooled_total;
}

#undef GRANGAS_SAMPLER_CURVES

}  // namespace grangas::measure
