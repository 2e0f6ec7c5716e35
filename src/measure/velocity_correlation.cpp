// measure/velocity_correlation.cpp — exact short range + FFT long range, blended.
#include "measure/velocity_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "measure/pair_shells.hpp"
#include "measure/shell_transform.hpp"

namespace grangas::measure {

double resolved_r_max(const MeasureParams& cfg, double L) {
  const double r = cfg.r_max > 0 ? cfg.r_max : std::min(30.0, 0.5 * L);
  return std::min(r, 0.5 * L);
}

CorrelationPass::CorrelationPass(const MeasureParams& cfg, double L)
    : l_(L),
      threads_(std::max(1, cfg.threads)),
      shells_(1.0, cfg.shell_width, resolved_r_max(cfg, L)) {
  if (shells_.n < 1) throw std::invalid_argument("correlations: no shell between sigma and r_max");
  n_exact_ = std::min(shells_.n, shells_.count_below(std::min(cfg.exact_range, 0.5 * L)));
  if (n_exact_ < shells_.n) {
    j_blend_ = std::min(n_exact_, shells_.count_below(cfg.exact_range - kBlendWidth));
    grid_ = std::make_unique<FftGrid>(L, cfg.fft_spacing, threads_);
  } else {
    j_blend_ = n_exact_;
  }
}

CorrelationPass::~CorrelationPass() = default;

CorrelationCurves CorrelationPass::compute(const std::vector<Vec3>& pos,
                                           const std::vector<Vec3>& vel, double temperature) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double n = double(pos.size());
  const double pair_density = n * (n - 1.0) / (l_ * l_ * l_);  // ordered pairs per volume^2
  auto ratio = [&](double num, double den) { return den > 0 ? num / den / temperature : nan; };
  CorrelationCurves c;
  c.parallel.assign(shells_.n, nan);
  c.g.assign(shells_.n, nan);
  c.parallel_fft.assign(shells_.n, nan);
  c.g_fft.assign(shells_.n, nan);
  const PairShellSums ex = exact_pair_sums(pos, vel, l_, shells_, n_exact_, threads_);
  c.pre.resize(n_exact_), c.post.resize(n_exact_), c.pre_fraction.resize(n_exact_);
  for (int j = 0; j < n_exact_; ++j) {
    c.parallel[j] = ratio(ex.par[j], ex.pairs[j]);
    c.g[j] = 2.0 * ex.pairs[j] / (pair_density * shells_.volume(j));
    c.pre[j] = ratio(ex.par_pre[j], ex.pairs_pre[j]);
    c.post[j] = ratio(ex.par_post[j], ex.pairs_post[j]);
    c.pre_fraction[j] = ex.pairs[j] > 0 ? ex.pairs_pre[j] / ex.pairs[j] : nan;
  }
  if (!grid_) return c;
  const ShellSums ft =
      shell_transform(grid_->spectra(pos, vel), l_, shells_, j_blend_, shells_.n, threads_);
  for (int j = j_blend_; j < shells_.n; ++j) {
    const double par_f = ratio(ft.par[j - j_blend_], ft.pairs[j - j_blend_]);
    const double g_f = ft.pairs[j - j_blend_] / (pair_density * shells_.volume(j));
    c.parallel_fft[j] = par_f, c.g_fft[j] = g_f;
    if (j >= n_exact_) {
      c.parallel[j] = par_f, c.g[j] = g_f;
      continue;
    }
    // Linear hand-over across the overlap: weight of the FFT value grows from 0 to 1.
    const double w = (j - j_blend_ + 0.5) / double(n_exact_ - j_blend_);
    c.parallel[j] = (1 - w) * c.parallel[j] + w * par_f;
    c.g[j] = (1 - w) * c.g[j] + w * g_f;
  }
  return c;
}

}  // namespace grangas::measure
