// theory/mixture.cpp — BMCSL contact values, Garzo-Dufty cooling rates and the temperature
// ratios of free cooling and white-noise heating (theory/mixture.hpp, docs/mixtures.md).
#include "theory/mixture.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "core/errors.hpp"

namespace grangas::theory {

namespace {


size_t count(const MixtureState& m) {
  return m.species.size();
}

double sigma_st(const MixtureState& m, size_t s, size_t t) {
  return 0.5 * (m.species[s].diameter + m.species[t].diameter);
}

// Solves a x = b in place (Gaussian elimination with partial pivoting; K <= a few dozen).
// False if a is singular.
bool solve(std::vector<double> a, std::vector<double>& b) {
  const size_t k = b.size();
  for (size_t c = 0; c < k; ++c) {
    size_t p = c;
    for (size_t r = c + 1; r < k; ++r)
      if (std::abs(a[r * k + c]) > std::abs(a[p * k + c])) p = r;
    if (!(std::abs(a[p * k + c]) > 0)) return false;
    for (size_t j = 0; j < k; ++j) std::swap(a[c * k + j], a[p * k + j]);
    std::swap(b[c], b[p]);
    for (size_t r = c + 1; r < k; ++r) {
      const double f = a[r * k + c] / a[c * k + c];
      for (size_t j = c; j < k; ++j) a[r * k + j] -= f * a[c * k + j];
      b[r] -= f * b[c];
    }
  }
  for (size_t c = k; c-- > 0;) {
    for (size_t j = c + 1; j < k; ++j) b[c] -= a[c * k + j] * b[j];
    b[c] /= a[c * k + c];
  }
  return true;
}

// gamma (sum x gamma = 1) with rate(s, gamma) equal for all s: Newton's method on log gamma
// with a numerical Jacobian and a halving line search. The K equations are
// rate_s - rate_K = 0 (s < K) and sum x gamma - 1 = 0, at T = 1.
std::vector<double> equal_rates(
    const MixtureState& m, const std::function<double(size_t, const std::vector<double>&)>& rate,
    const char* what) {
  const size_t k = count(m);
  std::vector<double> u(k, 0.0);  // log gamma
  auto residual = [&](const std::vector<double>& lu) {
    std::vector<double> g(k), f(k);
    for (size_t s = 0; s < k; ++s) g[s] = std::exp(lu[s]);
    double norm = 0;
    for (size_t s = 0; s < k; ++s) norm += m.species[s].fraction * g[s];
    const double last = rate(k - 1, g);
    for (size_t s = 0; s + 1 < k; ++s) f[s] = rate(s, g) - last;
    f[k - 1] = norm - 1.0;
    return f;
  };
  auto size = [](const std::vector<double>& f) {
    double s = 0;
    for (double x : f) s += x * x;
    return std::sqrt(s);
  };
  std::vector<double> f = residual(u);
  for (int iter = 0; iter < 200 && size(f) > 1e-15; ++iter) {
    std::vector<double> jac(k * k);
    for (size_t c = 0; c < k; ++c) {
      const double h = 1e-6;
      std::vector<double> up = u, um = u;
      up[c] += h;
      um[c] -= h;
      const std::vector<double> fp = residual(up), fm = residual(um);
      for (size_t r = 0; r < k; ++r) jac[r * k + c] = (fp[r] - fm[r]) / (2 * h);
    }
    std::vector<double> step = f;
    if (!solve(jac, step)) break;
    double lambda = 1;
    std::vector<double> next(k), fn;
    for (int half = 0; half < 40; ++half, lambda *= 0.5) {
      for (size_t s = 0; s < k; ++s) next[s] = u[s] - lambda * step[s];
      fn = residual(next);
      if (size(fn) < size(f)) break;
    }
    if (!(size(fn) < size(f))) break;
    u = next;
    f = fn;
  }
  double scale = 0;  // the rates' own size, for the convergence verdict
  std::vector<double> g(k);
  for (size_t s = 0; s < k; ++s) g[s] = std::exp(u[s]);
  for (size_t s = 0; s < k; ++s) scale = std::max(scale, std::abs(rate(s, g)));
  if (!(size(f) <= 1e-10 * std::max(scale, 1e-300) + 1e-13))
    throw InputError(fmt::format("theory: the {} temperature ratios did not converge", what));
  return g;
}

}  // namespace

void check_mixture(const MixtureState& m) {
  const size_t k = count(m);
  if (k == 0) throw InputError("theory: a mixture needs at least one species");
  double sum = 0;
  for (const MixtureSpecies& s : m.species) {
    if (!(s.diameter > 0 && std::isfinite(s.diameter) && s.mass > 0 && std::isfinite(s.mass)))
      throw InputError("theory: species diameters and masses must be finite numbers > 0");
    if (!(s.fraction >= 0 && s.fraction <= 1))
      throw InputError("theory: species fractions must be in [0, 1]");
    sum += s.fraction;
  }
  if (!(std::abs(sum - 1.0) <= 1e-9)) throw InputError("theory: species fractions must sum to 1");
  if (m.restitution.size() != k * k)
    throw InputError("theory: the restitution table must have K x K entries");
  for (size_t s = 0; s < k; ++s)
    for (size_t t = 0; t < k; ++t) {
      const double e = m.restitution[s * k + t];
      if (!(e >= 0 && e <= 1) || e != m.restitution[t * k + s])
        throw InputError("theory: pair restitutions must be symmetric and in [0, 1]");
    }
  if (!(m.volume_fraction > 0 && m.volume_fraction < 0.74))
    throw InputError("theory: the volume fraction must be in (0, 0.74)");
}

std::vector<double> number_densities(const MixtureState& m) {
  double s3 = 0;
  for (const MixtureSpecies& s : m.species) s3 += s.fraction * s.diameter * s.diameter * s.diameter;
  const double n = m.volume_fraction / (std::numbers::pi / 6 * s3);
  std::vector<double> out;
  for (const MixtureSpecies& s : m.species) out.push_back(s.fraction * n);
  return out;
}

std::vector<double> bmcsl_contact_values(const MixtureState& m) {
  const size_t k = count(m);
  const std::vector<double> n = number_densities(m);
  double xi2 = 0, xi3 = 0;
  for (size_t s = 0; s < k; ++s) {
    const double d = m.species[s].diameter;
    xi2 += std::numbers::pi / 6 * n[s] * d * d;
    xi3 += std::numbers::pi / 6 * n[s] * d * d * d;
  }
  std::vector<double> chi(k * k);
  for (size_t s = 0; s < k; ++s)
    for (size_t t = 0; t < k; ++t) {
      const double a = m.species[s].diameter, b = m.species[t].diameter;
      const double d = a * b / (a + b), w = 1 - xi3;
      chi[s * k + t] = 1 / w + 3 * d * xi2 / (w * w) + 2 * d * d * xi2 * xi2 / (w * w * w);
    }
  return chi;
}

std::vector<double> cooling_rates(const MixtureState& m, const std::vector<double>& temp) {
  const size_t k = count(m);
  const std::vector<double> n = number_densities(m), chi = bmcsl_contact_values(m);
  std::vector<double> zeta(k, 0.0);
  for (size_t s = 0; s < k; ++s)
    for (size_t t = 0; t < k; ++t) {
      const double ms = m.species[s].mass, mt = m.species[t].mass, e = m.restitution[s * k + t];
      const double mu_ts = mt / (ms + mt), sig = sigma_st(m, s, t);
      const double speed = std::sqrt(2 * temp[s] / ms + 2 * temp[t] / mt);
      const double bracket = 1 - 0.5 * mu_ts * (1 + e) * (1 + ms * temp[t] / (mt * temp[s]));
      zeta[s] += 8 * std::sqrt(std::numbers::pi) / 3 * n[t] * chi[s * k + t] * sig * sig * mu_ts * (1 + e) *
                 speed * bracket;
    }
  return zeta;
}

std::vector<double> collision_frequencies(const MixtureState& m, const std::vector<double>& temp) {
  const size_t k = count(m);
  const std::vector<double> n = number_densities(m), chi = bmcsl_contact_values(m);
  std::vector<double> nu(k * k);
  for (size_t s = 0; s < k; ++s)
    for (size_t t = 0; t < k; ++t) {
      const double sig = sigma_st(m, s, t);
      const double a = temp[s] / m.species[s].mass + temp[t] / m.species[t].mass;
      nu[s * k + t] = n[t] * chi[s * k + t] * std::numbers::pi * sig * sig * std::sqrt(8 * a / std::numbers::pi);
    }
  return nu;
}

std::vector<double> cooling_temperature_ratios(const MixtureState& m) {
  check_mixture(m);
  return equal_rates(
      m, [&](size_t s, const std::vector<double>& g) { return cooling_rates(m, g)[s]; },
      "free-cooling");
}

std::vector<double> heated_temperature_ratios(const MixtureState& m) {
  check_mixture(m);
  bool elastic = true;
  for (double e : m.restitution) elastic = elastic && e == 1;
  if (elastic) throw InputError("theory: a heated mixture with every e_st = 1 has no steady state");
  return equal_rates(
      m,
      [&](size_t s, const std::vector<double>& g) {
        return m.species[s].mass * cooling_rates(m, g)[s] * g[s];
      },
      "heated");
}

// m_s zeta_s(gamma) gamma_s (equal for all s at the ratios), averaged with the fractions.
static double heating_constant(const MixtureState& m) {
  const std::vector<double> g = heated_temperature_ratios(m), z = cooling_rates(m, g);
  double c = 0;
  for (size_t s = 0; s < count(m); ++s)
    c += m.species[s].fraction * m.species[s].mass * z[s] * g[s];
  return c;
}

double heated_temperature(const MixtureState& m, double strength) {
  return std::cbrt(std::pow(2 * strength / heating_constant(m), 2.0));
}

double heated_strength(const MixtureState& m, double temperature) {
  return 0.5 * heating_constant(m) * std::pow(temperature, 1.5);
}

}  // namespace grangas::theory
