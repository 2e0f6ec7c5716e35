// measure/fft_grid.cpp — CIC assignment, FFTW transforms and m^2-binned pair spectra.
#include "measure/fft_grid.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <thread>

namespace grangas::measure {

int fft_friendly_size(int min_n) {
  for (int n = std::max(2, min_n + (min_n % 2));; n += 2) {
    int r = n;
    for (int p : {2, 3, 5, 7})
      while (r % p == 0) r /= p;
    if (r == 1) return n;
  }
}

namespace {
// FFTW's planner (plan creation and destruction) is process-wide state and not re-entrant; this
// lock mirrors that one global of FFTW. Executing plans needs no lock.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

// FFTW's double and single precision interfaces under one name.
template <class R>
struct Fftw;
template <>
struct Fftw<double> {
  using Plan = fftw_plan;
  static double* alloc(std::size_t n) { return fftw_alloc_real(n); }
  static void free(double* p) { fftw_free(p); }
  static Plan plan(int g, double* r, int threads) {
    fftw_init_threads();
    fftw_plan_with_nthreads(threads);
    return fftw_plan_dft_r2c_3d(g, g, g, r, reinterpret_cast<fftw_complex*>(r), FFTW_ESTIMATE);
  }
  static void execute(Plan p) { fftw_execute(p); }
  static void destroy(Plan p) { fftw_destroy_plan(p); }
};
template <>
struct Fftw<float> {
  using Plan = fftwf_plan;
  static float* alloc(std::size_t n) { return fftwf_alloc_real(n); }
  static void free(float* p) { fftwf_free(p); }
  static Plan plan(int g, float* r, int threads) {
    fftwf_init_threads();
    fftwf_plan_with_nthreads(threads);
    return fftwf_plan_dft_r2c_3d(g, g, g, r, reinterpret_cast<fftwf_complex*>(r), FFTW_ESTIMATE);
  }
  static void execute(Plan p) { fftwf_execute(p); }
  static void destroy(Plan p) { fftwf_destroy_plan(p); }
};

// G x G x 2(G/2+1), in-place r2c: the only grid. Held only inside spectra() (open() /
// close()), so that it does not add to the memory of the rest of the run (the engine, the
// checkpoints); planning with FFTW_ESTIMATE each time costs milliseconds.
template <class R>
struct Grid {
  R* real = nullptr;
  typename Fftw<R>::Plan plan = nullptr;
  Grid(int g, int threads) {
    const std::size_t ncomplex = std::size_t(g) * g * (g / 2 + 1);
    real = Fftw<R>::alloc(2 * ncomplex);
    if (!real) throw std::bad_alloc();
    std::lock_guard<std::mutex> lock(planner_mutex());
    plan = Fftw<R>::plan(g, real, threads);
    if (!plan) {
      Fftw<R>::free(real);
      throw std::runtime_error("fft grid: FFTW plan failed");
    }
  }
  ~Grid() {
    {
      std::lock_guard<std::mutex> lock(planner_mutex());
      Fftw<R>::destroy(plan);
    }
    Fftw<R>::free(real);
  }
  Grid(const Grid&) = delete;
  Grid& operator=(const Grid&) = delete;
};

}  // namespace

struct FftGrid::Impl {
  // Per axis index: k component, shot-noise factor, and taper / window^2 (the product over the
  // three axes of these separable factors is the per-mode weight; no exp() per mode).
  std::vector<double> kax, shot, weight;
  std::vector<double> modes;  // k vectors per m^2
};

FftGrid::FftGrid(double box_length, double spacing, int threads, Precision precision)
    : impl_(std::make_unique<Impl>()),
      l_(box_length),
      threads_(std::max(1, threads)),
      single_(precision == Precision::Single) {
  if (!(spacing > 0) || !(box_length > 0)) throw std::invalid_argument("fft grid: bad spacing");
  g_ = fft_friendly_size(int(std::ceil(box_length / spacing - 1e-9)));
  h_ = l_ / g_;
  s_ = 1.2 * h_;
  m2_max_ = (g_ / 2 - 1) * (g_ / 2 - 1);
  impl_->weight.resize(g_), impl_->shot.resize(g_), impl_->kax.resize(g_);
  for (int i = 0; i < g_; ++i) {
    const int m = i < g_ / 2 ? i : i - g_;
    const double k = 2.0 * std::numbers::pi * m / l_, x = 0.5 * k * h_;
    const double sinc = m == 0 ? 1.0 : std::sin(x) / x;
    const double win = sinc * sinc;  // CIC window per axis
    impl_->kax[i] = k;
    impl_->weight[i] = std::exp(-0.5 * k * k * s_ * s_) / (win * win);
    impl_->shot[i] = 1.0 - 2.0 / 3.0 * std::sin(x) * std::sin(x);  // sum over aliases of W^2
  }
  impl_->modes.assign(m2_max_ + 1, 0.0);
  for (int ix = 0; ix < g_; ++ix)
    for (int iy = 0; iy < g_; ++iy)
      for (int iz = 0; iz <= g_ / 2; ++iz) {
        const int mx = ix < g_ / 2 ? ix : ix - g_, my = iy < g_ / 2 ? iy : iy - g_;
        const int m2 = mx * mx + my * my + iz * iz;
        if (m2 > m2_max_) break;
        impl_->modes[m2] += iz == 0 ? 1.0 : 2.0;
      }
}

FftGrid::~FftGrid() = default;

// Cloud-in-cell: each particle's charge (1; v_a for component a < 3; v_0 + v_1, v_0 + v_2,
// v_1 + v_2 for components 4, 5, 6)
// shared among the 8 surrounding grid points.
template <class R>
void FftGrid::assign(R* f, const std::vector<Vec3>& pos, const std::vector<Vec3>* vel,
                     int component) const {
  const std::size_t nzp = 2 * (g_ / 2 + 1);
  std::memset(f, 0, sizeof(R) * std::size_t(g_) * g_ * nzp);
  const double inv_h = 1.0 / h_;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const double q = !vel ? 1.0
                     : component < 3
                         ? (*vel)[i][component]
                         : (*vel)[i][component == 6 ? 1 : 0] + (*vel)[i][component == 4 ? 1 : 2];
    int i0[3];
    double w1[3];
    for (int a = 0; a < 3; ++a) {
      const double u = pos[i][a] * inv_h;
      const double fl = std::floor(u);
      i0[a] = ((int(fl) % g_) + g_) % g_;
      w1[a] = u - fl;
    }
    for (int dx = 0; dx < 2; ++dx) {
      const std::size_t ix = (i0[0] + dx) % g_;
      const double wx = dx ? w1[0] : 1.0 - w1[0];
      for (int dy = 0; dy < 2; ++dy) {
        const std::size_t iy = (i0[1] + dy) % g_;
        const double wxy = wx * (dy ? w1[1] : 1.0 - w1[1]) * q;
        R* row = f + (ix * g_ + iy) * nzp;
        row[i0[2]] += R(wxy * (1.0 - w1[2]));
        row[(i0[2] + 1) % g_] += R(wxy * w1[2]);
      }
    }
  }
}

PairSpectra FftGrid::spectra(const std::vector<Vec3>& pos, const std::vector<Vec3>& vel) {
  return single_ ? spectra_as<float>(pos, vel) : spectra_as<double>(pos, vel);
}

template <class R>
PairSpectra FftGrid::spectra_as(const std::vector<Vec3>& pos, const std::vector<Vec3>& vel) {
  const int g = g_, nz = g / 2 + 1;
  const Impl& im = *impl_;
  double self_m[3][3] = {};  // sum_i v_ia v_ib (self term of the momentum pair spectra)
  for (const Vec3& v : vel)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) self_m[a][b] += v[a] * v[b];
  const double n_part = double(pos.size());
  PairSpectra sp;
  for (auto* v : {&sp.nn, &sp.tr, &sp.kck}) v->assign(m2_max_ + 1, 0.0);
  Grid<R> grid(g_, threads_);
  const auto* out = reinterpret_cast<const std::complex<R>*>(grid.real);
  // |F_k|^2 in double from the stored (float or double) transform.
  auto norm = [&](std::size_t idx) {
    const double re = out[idx].real(), imag = out[idx].imag();
    return re * re + imag * imag;
  };
  // Loops over the half spectrum; kz = 0 modes appear with both signs of (kx, ky), so weight 1.
  auto for_modes = [&](auto&& body) {
    auto rows = [&](int t) {
      for (int ix = t; ix < g; ix += threads_) {
        const int mx = ix < g / 2 ? ix : ix - g;
        for (int iy = 0; iy < g; ++iy) {
          const int my = iy < g / 2 ? iy : iy - g;
          for (int iz = 0; iz < nz; ++iz) {
            const int m2 = mx * mx + my * my + iz * iz;
            if (m2 > m2_max_) break;
            body(t, (std::size_t(ix) * g + iy) * nz + iz, ix, iy, iz, m2, iz == 0 ? 1.0 : 2.0);
          }
        }
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads_; ++t) pool.emplace_back(rows, t);
    rows(0);
    for (auto& th : pool) th.join();
  };
  // Per-thread accumulators to avoid races on the m^2 bins.
  std::vector<std::vector<double>> acc(threads_, std::vector<double>(m2_max_ + 1, 0.0));
  auto flush = [&](std::vector<double>& target) {
    for (auto& a : acc) {
      for (int m = 0; m <= m2_max_; ++m) target[m] += a[m];
      std::fill(a.begin(), a.end(), 0.0);
    }
  };
  // Taper / window^2 and the shot factor of one mode, from the separable axis tables.
  auto factor = [&](int ix, int iy, int iz, double& wt, double& shot) {
    wt = im.weight[ix] * im.weight[iy] * im.weight[iz];
    shot = im.shot[ix] * im.shot[iy] * im.shot[iz];
  };
  auto k2_of = [&](int ix, int iy, int iz) {
    return im.kax[ix] * im.kax[ix] + im.kax[iy] * im.kax[iy] + im.kax[iz] * im.kax[iz];
  };
  // Density.
  assign(grid.real, pos, nullptr, 0);
  Fftw<R>::execute(grid.plan);
  for_modes([&](int t, std::size_t idx, int ix, int iy, int iz, int m2, double wz) {
    double wt, shot;
    factor(ix, iy, iz, wt, shot);
    acc[t][m2] += wz * wt * (norm(idx) - n_part * shot);
  });
  flush(sp.nn);
  // Momentum components. kck needs |k^.p_k|^2 = sum_ab k^_a k^_b Re(p_a p_b*), whose cross
  // terms come from the transforms of v_a + v_b (Re(p_a p_b*) = (|p_a + p_b|^2 - |p_a|^2 -
  // |p_b|^2) / 2): six transforms through one grid instead of two grids (at the paper's
  // N = 477,500 one grid is 330 bytes per particle). Each transform adds its share to the bins.
  auto khat = [&](int ix, int iy, int iz, double* kh) {
    const double inv = 1.0 / std::sqrt(k2_of(ix, iy, iz));
    kh[0] = im.kax[ix] * inv, kh[1] = im.kax[iy] * inv, kh[2] = im.kax[iz] * inv;
  };
  for (int a = 0; a < 3; ++a) {  // |p_a|^2: the trace, and k^_a (k^_a - sum_{b != a} k^_b) in kck
    assign(grid.real, pos, &vel, a);
    Fftw<R>::execute(grid.plan);
    for_modes([&](int t, std::size_t idx, int ix, int iy, int iz, int m2, double wz) {
      double wt, shot;
      factor(ix, iy, iz, wt, shot);
      acc[t][m2] += wz * wt * (norm(idx) - self_m[a][a] * shot);
    });
    flush(sp.tr);
    for_modes([&](int t, std::size_t idx, int ix, int iy, int iz, int m2, double wz) {
      if (m2 == 0) return;
      double wt, shot, kh[3];
      factor(ix, iy, iz, wt, shot);
      khat(ix, iy, iz, kh);
      const double c = kh[a] * (kh[a] - kh[(a + 1) % 3] - kh[(a + 2) % 3]);
      acc[t][m2] += wz * wt * c * norm(idx);
    });
    flush(sp.kck);
  }
  for (int a = 0; a < 3; ++a) {  // |p_a + p_b|^2 with weight k^_a k^_b, pairs (0,1) (0,2) (1,2)
    const int first = a == 2 ? 1 : 0, b = a == 0 ? 1 : 2;
    assign(grid.real, pos, &vel, 4 + a);
    Fftw<R>::execute(grid.plan);
    for_modes([&](int t, std::size_t idx, int ix, int iy, int iz, int m2, double wz) {
      if (m2 == 0) return;
      double wt, shot, kh[3];
      factor(ix, iy, iz, wt, shot);
      khat(ix, iy, iz, kh);
      acc[t][m2] += wz * wt * kh[first] * kh[b] * norm(idx);
    });
    flush(sp.kck);
  }
  for_modes([&](int t, std::size_t, int ix, int iy, int iz, int m2, double wz) {  // self term
    if (m2 == 0) return;
    double wt, shot, kh[3];
    factor(ix, iy, iz, wt, shot);
    khat(ix, iy, iz, kh);
    double self = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) self += kh[a] * kh[b] * self_m[a][b];
    acc[t][m2] -= wz * wt * self * shot;
  });
  flush(sp.kck);
  sp.modes = im.modes;
  return sp;
}

}  // namespace grangas::measure
