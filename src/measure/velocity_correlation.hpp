// measure/velocity_correlation.hpp — the parallel velocity correlation <v1|| v2||>(r) / T of
// Eq. 23-25 and the pair distribution g(r) for one data set, "parallel" meaning along the line of
// centres. Short range (r < exact_range) is summed exactly over pairs (pair_shells.hpp), also
// split into approaching / separating pairs; long range comes from FFTs of the momentum density
// (fft_grid.hpp, shell_transform.hpp). Over the last sigma below exact_range both are computed and
// blended linearly, so the curve goes over from one to the other without a step.
#pragma once
#include <memory>
#include <vector>

#include "core/vec3.hpp"
#include "measure/fft_grid.hpp"
#include "measure/measure_params.hpp"
#include "measure/shells.hpp"

namespace grangas::measure {

struct CorrelationCurves {
  std::vector<double> parallel;  // [shells] <v1|| v2||> / T, Eq. 25 (pair average)
  std::vector<double> g;         // [shells] pair distribution, ordered pairs / (N (N-1)/V V_shell)
  std::vector<double> pre;       // [exact shells] approaching pairs (r12.v12 < 0)
  std::vector<double> post;      // [exact shells] separating pairs (r12.v12 > 0)
  std::vector<double> pre_fraction;         // [exact shells] approaching / all pairs in the shell
  std::vector<double> parallel_fft, g_fft;  // [shells] FFT values alone (NaN below blend_begin)
};

class CorrelationPass {
 public:
  // r_max = cfg.r_max or min(30, L/2); shells from sigma in steps of cfg.shell_width.
  CorrelationPass(const MeasureParams& cfg, double box_length);
  ~CorrelationPass();

  // vel: peculiar velocities v - ⟨v⟩; temperature: T of the data set (Eq. 6).
  CorrelationCurves compute(const std::vector<Vec3>& pos, const std::vector<Vec3>& vel,
                            double temperature);

  const Shells& shells() const { return shells_; }
  int exact_shells() const { return n_exact_; }        // shells summed exactly (pre/post exist)
  int blend_begin() const { return j_blend_; }         // first shell where the FFT value enters
  const FftGrid* grid() const { return grid_.get(); }  // null when r_max <= exact_range

  // Width of the exact/FFT overlap, in sigma.
  static constexpr double kBlendWidth = 1.0;

 private:
  double l_;
  int threads_;
  Shells shells_;
  int n_exact_ = 0, j_blend_ = 0;
  std::unique_ptr<FftGrid> grid_;
};

// r_max actually used: cfg value, or min(30, L/2) when 0; never beyond L/2.
double resolved_r_max(const MeasureParams& cfg, double box_length);

}  // namespace grangas::measure
