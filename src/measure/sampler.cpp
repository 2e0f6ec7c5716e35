// measure/sampler.cpp — per-data-set measurement and accumulation.
#include "measure/sampler.hpp"

#include <cmath>
#include <stdexcept>

#include "measure/sonine.hpp"
#include "measure/thermal.hpp"

namespace grangas::measure {

Sampler::Sampler(const MeasureParams& cfg, double box_length, SpeciesSpec species)
    : cfg_(cfg), l_(box_length), bins_(cfg.speed_bin, cfg.speed_max), species_(std::move(species)) {
  if (!(box_length > 0)) throw std::invalid_argument("sampler: box_length must be > 0");
  if (cfg.sonine_order < 1)
    throw std::invalid_argument("sampler: measure.sonine_order must be >= 1");
  if (cfg.tail_window.size() != 2 || cfg.power_law_window.size() != 2)
    throw std::invalid_argument("sampler: tail_window and power_law_window need two values");
  pooled_counts_.assign(bins_.n, 0.0);
  if (cfg.correlations) corr_ = std::make_unique<CorrelationPass>(cfg, box_length);
}

Sampler::~Sampler() = default;
Sampler::Sampler(Sampler&&) noexcept = default;

void Sampler::add(const Snapshot& snap) {
  add(snap, nullptr);
}

void Sampler::add(Snapshot&& snap) {
  std::vector<uint32_t>().swap(snap.id);
  add(snap, &snap.vel);
}

void Sampler::add(const Snapshot& snap, std::vector<Vec3>* pec) {
  if (snap.vel.empty()) throw std::invalid_argument("sampler: snapshot without particles");
  if (snap.box_length > 0 && std::abs(snap.box_length - l_) > 1e-9 * l_)
    throw std::invalid_argument("sampler: snapshot box_length differs from the sampler's");
  if (!species_.empty()) {
    const SpeciesRow row = species_row(snap, species_, bins_);
    species_values_.add(row.values);
    species_f_.add(row.f);
  }
  const ThermalState th = thermal_state(snap.vel);
  {  // c2 is released before the correlation pass, the peak of a run's memory
    const std::vector<double> c2 = scaled_speeds_squared(snap.vel, th);

    // Speed distribution (Eq. 18, 22) and its pooled counts for the tail fit.
    const SpeedHistogram h = histogram_speeds(c2, bins_);
    const SpeedCurves sc = speed_curves(h, bins_);
    f_.add(sc.f);
    g_.add(sc.g);
    f_tilde_.add(sc.f_tilde);
    for (int k = 0; k < bins_.n; ++k) pooled_counts_[k] += h.counts[k];
    pooled_total_ += h.total;

    // Sonine coefficients (Eq. 20, Eq. 21, and Eq. 20 on the histogram as a diagnostic).
    const SonineEstimate se = sonine_coefficients(c2, cfg_.sonine_order);
    son_orth_.add(se.orthogonality);
    son_rec_.add(se.recursion);
    son_hist_.add(sonine_from_histogram(h.counts, h.total, bins_.dc, cfg_.sonine_order));
  }

  time_.add(snap.time);
  temperature_.add(th.temperature);
  n_particles_.add(double(snap.vel.size()));

  if (!corr_) return;
  if (snap.pos.size() != snap.vel.size())
    throw std::invalid_argument(
        "sampler: correlations need positions (set measure.correlations = false)");
  std::vector<Vec3> own;
  if (!pec) {
    own.resize(snap.vel.size());
    pec = &own;
  }
  // In place when pec is &snap.vel: element i is read before it is written, nothing after.
  for (std::size_t i = 0; i < pec->size(); ++i) (*pec)[i] = snap.vel[i] - th.mean_velocity;
  const CorrelationCurves cc = corr_->compute(snap.pos, *pec, th.temperature);
  par_.add(cc.parallel);
  gr_.add(cc.g);
  pre_.add(cc.pre);
  post_.add(cc.post);
  pre_fraction_.add(cc.pre_fraction);
  const std::vector<double> r = corr_->shells().centres(corr_->exact_shells());
  const double nan = std::nan("");
  const ContactFit cp = extrapolate_contact(r, cc.pre), cq = extrapolate_contact(r, cc.post);
  contact_set_.add(std::vector<double>{cp.ok ? cp.value : nan, cq.ok ? cq.value : nan});
}

TailFit Sampler::tail_fit() const {
  return fit_tail(bins_.edges(), pooled_counts_, cfg_.tail_window[0], cfg_.tail_window[1]);
}

PowerLawFit Sampler::power_law_fit() const {
  if (!corr_ || par_.data_sets() == 0) return {};
  const std::vector<double> r = corr_->shells().centres(corr_->shells().n);
  const std::vector<double> sd = par_.std(), cnt = par_.count();
  std::vector<double> err(sd.size());
  for (std::size_t j = 0; j < sd.size(); ++j) err[j] = sd[j] / std::sqrt(cnt[j]);
  return fit_power_law(r, par_.mean(), err, cfg_.power_law_window[0], cfg_.power_law_window[1]);
}

ContactFit Sampler::contact_fit(bool pre_collisional) const {
  if (!corr_ || pre_.data_sets() == 0) return {};
  const std::vector<double> r = corr_->shells().centres(corr_->exact_shells());
  return extrapolate_contact(r, pre_collisional ? pre_.mean() : post_.mean());
}

}  // namespace grangas::measure
