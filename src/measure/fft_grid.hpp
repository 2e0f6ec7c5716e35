// measure/fft_grid.hpp — the FFT side of the long-range velocity correlation (Sec. IV B 1).
//
// The density n(x) = sum_i delta(x - x_i) and the momentum density p_a(x) = sum_i v_ia delta(..)
// (peculiar velocities) are assigned to a G^3 grid by cloud-in-cell and Fourier transformed
// (FFTW, real-to-complex, in place; the grid in single precision by default, docs/performance.md).
// Per wave vector k = 2 pi m / L we form the pair spectra
//   c_nn(k) = |n_k|^2 - N,
//   tr c(k) = sum_a |p_a,k|^2 - sum_i |v_i|^2,   kck(k) = |k^.p_k|^2 - sum_i (k^.v_i)^2,
// i.e. the transforms of sum_{i != j} delta(r - r_ij) (times v_ia v_jb): the self term i = j is
// removed with its expected grid form N * prod_a (1 - 2/3 sin^2(k_a h/2)) (CIC shot noise), and
// the CIC window prod_a sinc^2(k_a h/2) is divided out. A Gaussian taper exp(-k^2 s^2 / 2),
// s = 1.2 h, suppresses aliasing near the Nyquist wave number; it smooths every shell sum by the
// same Gaussian in real space, numerator and denominator alike. Spectra are accumulated by the
// integer m^2, which is all that the shell integrals (shell_transform.hpp) need.
#pragma once
#include <memory>
#include <vector>

#include "core/vec3.hpp"

namespace grangas::measure {

struct PairSpectra {
  std::vector<double> nn, tr, kck;  // indexed by m^2 = mx^2 + my^2 + mz^2, up to m2_max
  std::vector<double> modes;        // number of k vectors with that m^2 (0: no data)
};

class FftGrid {
 public:
  // The grid's storage and transform. Single halves the memory of the correlation pass (at
  // N = 477,500 and spacing 0.4, 166 instead of 332 bytes per particle); the sums over modes
  // stay in double. Its error per mode is ~1e-7 log2(G^3) of the rms |F_k| (Parseval), a few
  // 1e-6 of the shot-noise level N per mode: tests/measure/test_fft_precision.cpp bounds it.
  enum class Precision { Single, Double };
  // Grid: the smallest even G = 2^a 3^b 5^c 7^d with L / G <= spacing. FFTW plans are made here.
  FftGrid(double box_length, double spacing, int threads, Precision precision = Precision::Single);
  ~FftGrid();
  FftGrid(const FftGrid&) = delete;
  FftGrid& operator=(const FftGrid&) = delete;

  int grid() const { return g_; }
  double spacing() const { return h_; }
  double smoothing() const { return s_; }  // Gaussian std per axis of the taper, in sigma
  int m2_max() const { return m2_max_; }   // sphere |m| < G/2

  // vel: peculiar velocities (sum zero). Not thread-safe (one scratch grid of G^3 values: the
  // cross terms of kck come from transforms of v_a + v_b, so no second grid is held).
  PairSpectra spectra(const std::vector<Vec3>& pos, const std::vector<Vec3>& vel);

 private:
  template <class R>
  PairSpectra spectra_as(const std::vector<Vec3>& pos, const std::vector<Vec3>& vel);
  template <class R>
  void assign(R* grid, const std::vector<Vec3>& pos, const std::vector<Vec3>* vel,
              int component) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double l_ = 0, h_ = 0, s_ = 0;
  int g_ = 0, threads_ = 1, m2_max_ = 0;
  bool single_ = true;
};

// Smallest even n >= min_n whose prime factors are all in {2, 3, 5, 7} (FFTW's fast sizes).
int fft_friendly_size(int min_n);

}  // namespace grangas::measure
