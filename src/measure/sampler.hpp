// measure/sampler.hpp — the measurement front end. A run driver does
//   measure::Sampler s(config.measure, box_length);
//   for each data set: s.add(snapshot);
//   s.summary_json();  write_results_h5(path, s.results(), config_toml_text, extra_scalars);
// and `grangas analyze DIR` does the same from stored snapshots. A DSMC solver (no positions)
// sets measure.correlations = false and passes snapshots with empty `pos`.
//
// Per data set: T (Eq. 6), f(c), g(c) (Eq. 18, 22), f~(c)/max (Fig. 9), a_1..a_K by Eq. 20 and
// Eq. 21, and with correlations the parallel velocity correlation (Eq. 25) for all / approaching
// / separating pairs, g(r) and the contact extrapolations. Accumulated: mean, std, count of each.
#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/snapshot.hpp"
#include "measure/fits.hpp"
#include "measure/measure_params.hpp"
#include "measure/result_set.hpp"
#include "measure/species_sampling.hpp"
#include "measure/speed_distribution.hpp"
#include "measure/stats.hpp"
#include "measure/tail_fit.hpp"
#include "measure/velocity_correlation.hpp"

namespace grangas::measure {

struct SamplerState;  // measure/sampler_state.hpp

// |a_1| above this is flagged (paper, below Eq. 19: "a_1 is less than 1e-4 in all cases").
inline constexpr double kA1Threshold = 1e-4;

class Sampler {
 public:
  // species: a mixture's names and masses; each data set then also gives T_s, T_s/T, a_1..a_3
  // and f_s(c) of every species in its own thermal units (measure/species_sampling.hpp).
  Sampler(const MeasureParams& cfg, double box_length, SpeciesSpec species = {});
  ~Sampler();
  Sampler(Sampler&&) noexcept;

  // One data set. Throws std::invalid_argument on an empty snapshot, a box of another size,
  // or correlations requested without positions.
  void add(const Snapshot& snap);
  // The same, consuming the snapshot: its velocities become the peculiar velocities of the
  // correlation pass in place and its ids are freed (24 + 4 bytes per particle less at the
  // run's peak, which is this pass). Same results bit for bit.
  void add(Snapshot&& snap);

  std::size_t data_sets() const { return temperature_.data_sets(); }
  const MeasureParams& config() const { return cfg_; }
  double box_length() const { return l_; }
  bool correlations() const { return bool(corr_); }

  // The summary.json fragment: sonine, sonine_recursion, tail, correlation, a1_check, ...
  nlohmann::json summary_json() const;
  // Everything for results.h5.
  ResultSet results() const;

  // Accumulated curves, for tests and callers that want numbers rather than files.
  const CurveStats& temperature() const { return temperature_; }
  const CurveStats& f() const { return f_; }
  const CurveStats& g() const { return g_; }
  const CurveStats& f_tilde() const { return f_tilde_; }
  const CurveStats& sonine() const { return son_orth_; }
  const CurveStats& sonine_recursion() const { return son_rec_; }
  const CurveStats& parallel() const { return par_; }
  const CurveStats& pair_distribution() const { return gr_; }
  const CurveStats& pre() const { return pre_; }
  const CurveStats& post() const { return post_; }
  const SpeedBins& speed_bins() const { return bins_; }
  const std::vector<double>& pooled_counts() const { return pooled_counts_; }
  const CorrelationPass* correlation_pass() const { return corr_.get(); }
  const SpeciesSpec& species() const { return species_; }
  // Rows [s * kSpeciesValues + SpeciesValue] and [s * bins + k] (empty without species).
  const CurveStats& species_values() const { return species_values_; }
  const CurveStats& species_f() const { return species_f_; }

  // Fits of the accumulated data (recomputed on each call).
  TailFit tail_fit() const;
  PowerLawFit power_law_fit() const;
  ContactFit contact_fit(bool pre_collisional) const;

  // Checkpoints and pooled replicas (sampler_state.cpp): the accumulated state as plain
  // numbers; restore() and merge() replay it so that the result equals, bit for bit, a
  // sampler that saw the same data sets in the same order.
  SamplerState state() const;
  void restore(const SamplerState& s);  // throws std::invalid_argument on a mismatched state
  void merge(const Sampler& other);     // appends other's data sets after this one's

 private:
  // pec: where the peculiar velocities go (&snap.vel itself, or nullptr: a vector of its own).
  void add(const Snapshot& snap, std::vector<Vec3>* pec);
  void add_species_results(ResultSet& rs) const;  // sampler_results.cpp
  MeasureParams cfg_;
  double l_;
  SpeedBins bins_;
  std::unique_ptr<CorrelationPass> corr_;
  CurveStats time_, temperature_, n_particles_, f_, g_, f_tilde_, son_orth_, son_rec_, son_hist_;
  CurveStats par_, gr_, pre_, post_, pre_fraction_, contact_set_;
  std::vector<double> pooled_counts_;
  double pooled_total_ = 0;
  SpeciesSpec species_;
  CurveStats species_values_, species_f_;
};

}  // namespace grangas::measure
