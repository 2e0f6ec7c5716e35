// measure/sampler_summary.cpp — the summary.json fragment of a Sampler.
#include <cmath>
#include <string>

#include "measure/blocking.hpp"
#include "measure/sampler.hpp"

namespace grangas::measure {
namespace {

// mean, std over data sets and the blocking standard error of entry i (measure/blocking.hpp).
nlohmann::json mean_std(const CurveStats& s, std::size_t i) {
  if (i >= s.size()) return {{"mean", nullptr}, {"std", nullptr}};
  std::vector<double> x;
  for (const auto& row : s.per_set()) x.push_back(i < row.size() ? row[i] : NAN);
  return blocking_json(blocking(x));
}

// {"a1": {mean, std}, ..., "aK": {...}}
nlohmann::json coefficients(const CurveStats& s, int K) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 1; k <= K; ++k) j["a" + std::to_string(k)] = mean_std(s, std::size_t(k - 1));
  return j;
}

}  // namespace

nlohmann::json Sampler::summary_json() const {
  nlohmann::json j;
  const int K = cfg_.sonine_order;
  j["data_sets"] = data_sets();
  if (!species_.empty()) {
    // Per species, in its own thermal units: T_s, T_s / T (T = sum x_s T_s), a_1..a_3 (Eq. 20).
    nlohmann::json& sp = j["species"] = nlohmann::json::object();
    for (std::size_t s = 0; s < species_.size(); ++s) {
      const std::size_t b = s * kSpeciesValues;
      sp[species_.names[s]] = {{"mass", species_.mass[s]},
                               {"temperature", mean_std(species_values_, b + kSpeciesT)},
                               {"temperature_ratio", mean_std(species_values_, b + kSpeciesRatio)},
                               {"a1", mean_std(species_values_, b + kSpeciesA1)},
                               {"a2", mean_std(species_values_, b + kSpeciesA2)},
                               {"a3", mean_std(species_values_, b + kSpeciesA3)}};
    }
  }
  j["temperature"] = mean_std(temperature_, 0);
  j["sonine"] = coefficients(son_orth_, K);            // Eq. 20, sample mean over particles
  j["sonine_recursion"] = coefficients(son_rec_, K);   // Eq. 21 / B5
  j["sonine_histogram"] = coefficients(son_hist_, K);  // Eq. 20 on the binned f(c): diagnostic

  // a_1 = 0 identically when T is taken from the same data (Eq. 6); a violation means the
  // scaling bookkeeping is broken, not physics.
  double a1_max = 0;
  for (const auto& row : son_orth_.per_set()) a1_max = std::max(a1_max, std::abs(row[0]));
  j["a1_check"] = {{"max_abs", finite_or_null(a1_max)},
                   {"threshold", kA1Threshold},
                   {"ok", data_sets() > 0 && a1_max < kA1Threshold}};

  const TailFit t = tail_fit();
  j["tail"] = {{"beta", t.ok ? finite_or_null(t.beta) : nullptr},
               {"beta_err", t.ok ? finite_or_null(t.beta_err) : nullptr},
               {"window", cfg_.tail_window},
               {"A", t.ok ? finite_or_null(t.A) : nullptr},
               {"chi2_dof", t.ok ? finite_or_null(t.chi2_dof) : nullptr},
               {"bins", t.bins},
               {"method", "Poisson ML fit of exp(C - A c^beta) to pooled bin counts of f~(c)"}};

  nlohmann::json c = {{"alpha", nullptr},           {"alpha_err", nullptr},
                      {"contact_pre", nullptr},     {"contact_post", nullptr},
                      {"first_shell_pre", nullptr}, {"first_shell_post", nullptr}};
  c["enabled"] = bool(corr_);
  if (corr_ && par_.data_sets() > 0) {
    const PowerLawFit p = power_law_fit();
    const ContactFit cp = contact_fit(true), cq = contact_fit(false);
    c["alpha"] = p.ok ? finite_or_null(p.alpha) : nullptr;
    c["alpha_err"] = p.ok ? finite_or_null(p.alpha_err) : nullptr;
    c["alpha_chi2_dof"] = p.ok ? finite_or_null(p.chi2_dof) : nullptr;
    c["power_law_window"] = cfg_.power_law_window;
    c["contact_pre"] = cp.ok ? finite_or_null(cp.value) : nullptr;
    c["contact_post"] = cq.ok ? finite_or_null(cq.value) : nullptr;
    // Spread of the per-data-set extrapolations (the paper gives no error for these, Fig. 14).
    c["contact_pre_std"] = finite_or_null(contact_set_.std()[0]);
    c["contact_post_std"] = finite_or_null(contact_set_.std()[1]);
    c["first_shell_pre"] = finite_or_null(pre_.mean()[0]);
    c["first_shell_post"] = finite_or_null(post_.mean()[0]);
    c["first_shell_all"] = finite_or_null(par_.mean()[0]);
    c["first_shell_r"] = corr_->shells().mid(0);
    c["units"] = "<v1|| v2||>/T (twice the paper's <c1|| c2||>, c = v/sqrt(2T))";
    c["exact_range"] = corr_->shells().lo(corr_->exact_shells());
    if (const FftGrid* gr = corr_->grid()) {
      c["fft_grid"] = gr->grid();
      c["fft_smoothing"] = gr->smoothing();
    }
  }
  j["correlation"] = c;
  return j;
}

}  // namespace grangas::measure
