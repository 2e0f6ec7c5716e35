// measure/measure_params.hpp — the samplers' own settings (the [measure] table of a run's config).
//
// Owned by measure, as EngineParams is by the engine: io/config aggregates this struct and
// declares its keys, ranges and docs once in io/config_schema.hpp; measure never includes io.
#pragma once
#include <vector>

namespace grangas::measure {

struct MeasureParams {
  double speed_bin = 0.1;                        // Delta c of f(c), g(c) (Eq. 18)
  double speed_max = 6.0;                        // histogram range 0..speed_max in c
  int sonine_order = 5;                          // K: a_1..a_K by Eq. 20 and Eq. 21
  std::vector<double> tail_window = {2.0, 4.0};  // c range for the tail exponent fit
  double shell_width = 0.1053;                   // delta r of Eq. 25, in sigma
  double r_max = 0;  // 0 = min(30, L/2); parse_config resolves it to that value
  std::vector<double> power_law_window = {2.0, 20.0};  // r/sigma range of the r^-(1+alpha) fit
  bool correlations = true;                            // velocity correlations (Sec. IV B)
  double exact_range = 4.0;  // r/sigma below which pairs are summed exactly (pre/post, contact)
  double fft_spacing = 0.4;  // largest FFT grid spacing in sigma for the long-range correlations
  int threads = 2;           // worker threads of the correlation pass (pair loop and FFTW)
  bool operator==(const MeasureParams&) const = default;
};

}  // namespace grangas::measure
