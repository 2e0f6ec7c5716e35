// theory/hcs.cpp — the homogeneous cooling state: a2 (first Sonine and two-term), Haff's law,
// Enskog shear viscosity and the shear-mode critical box size (see hcs.hpp, docs/theory.md).
#include "theory/hcs.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "theory/enskog.hpp"

namespace grangas::theory {

namespace {

void check_cooling_restitution(double e) {
  check_restitution(e);
  if (!(e < 1.0)) throw InputError("restitution = 1 has no homogeneous cooling state (e < 1)");
}

}  // namespace

double a2_hcs(int dimension, double e) {
  if (dimension != 2 && dimension != 3) {
    throw InputError("dimension = " + std::to_string(dimension) + " is not 2 or 3");
  }
  check_restitution(e);
  const double d = dimension;
  // Derivation in docs/theory.md: [mu4 - (d+2)(1+a2) mu2] / A = -(1-e^2)(1-2e^2)/2 + a2 (1+e) D/32
  // with D = P_d - 38 (d+2)(1-e) (P_d of the driven case), the (1+e) cancelling as in Eq. 12.
  const double den = 9.0 + 24.0 * d - (41.0 - 8.0 * d) * e + 30.0 * (1.0 - e) * e * e;
  return 16.0 * (1.0 - e) * (1.0 - 2.0 * e * e) / den;
}

double hcs_residual_c4(const CollisionMoments& m, double a2, double a3) {
  return m.mu4(a2, a3) - 5.0 * (1.0 + a2) * m.mu2(a2, a3);
}

double hcs_residual_c6(const CollisionMoments& m, double a2, double a3) {
  return m.mu6(a2, a3) - 26.25 * (1.0 + 3.0 * a2 - a3) * m.mu2(a2, a3);
}

SonineTwoTerm hcs_two_term_linear(double e) {
  check_cooling_restitution(e);
  const CollisionMoments m = collision_moments(CollisionKernel::HardSpheres, e);
  const QuadraticForm &q2 = m.mu2, &q4 = m.mu4, &q6 = m.mu6;
  // R4 = r0 + r_a2 a2 + r_a3 a3 and R6 likewise, keeping the terms linear in (a2, a3) of
  // mu4 - 5 (1 + a2) mu2 and mu6 - (105/4)(1 + 3 a2 - a3) mu2.
  const double k6 = 26.25;
  const double r0 = q4.c0 - 5.0 * q2.c0, r2 = q4.c_a2 - 5.0 * (q2.c_a2 + q2.c0),
               r3 = q4.c_a3 - 5.0 * q2.c_a3;
  const double s0 = q6.c0 - k6 * q2.c0, s2 = q6.c_a2 - k6 * (q2.c_a2 + 3.0 * q2.c0),
               s3 = q6.c_a3 - k6 * (q2.c_a3 - q2.c0);
  const double det = r2 * s3 - r3 * s2;
  SonineTwoTerm out;
  out.a2 = (-r0 * s3 + r3 * s0) / det;
  out.a3 = (-r2 * s0 + r0 * s2) / det;
  return out;
}

double HaffLaw::temperature(double t) const {
  const double x = 1.0 + t / t0;
  return t0_temperature / (x * x);
}

double HaffLaw::temperature_at_collisions(double c) const {
  return t0_temperature * std::exp(-gamma * c);
}

double HaffLaw::collisions_at_time(double t) const {
  return 2.0 / gamma * std::log1p(t / t0);
}

HaffLaw haff_law(double e, double nu, double t0_temperature, double a2) {
  check_cooling_restitution(e);
  HaffLaw h;
  h.t0_temperature = t0_temperature;
  const double zeta = cooling_rate(e, nu, t0_temperature, a2);
  h.t0 = 2.0 / zeta;
  h.gamma = zeta / collision_frequency(nu, t0_temperature, a2);
  return h;
}

double shear_viscosity(double e, double nu, double temperature, double a2) {
  check_restitution(e);
  check_volume_fraction(nu);
  check_temperature(temperature);
  const double c = chi(nu), pi = std::numbers::pi;
  const double eta0 = 5.0 / 16.0 * std::sqrt(temperature / pi);
  const double nu_eta = c * (1.0 - 0.25 * (1.0 - e) * (1.0 - e)) * (1.0 - a2 / 32.0);
  const double zeta = 5.0 / 12.0 * c * (1.0 - e * e) * (1.0 + 3.0 * a2 / 16.0);
  const double gamma = 128.0 / (5.0 * pi) * nu * nu * c * (1.0 + e) * (1.0 - a2 / 16.0);
  const double eta_k = (1.0 - 0.4 * (1.0 + e) * (1.0 - 3.0 * e) * nu * c) / (nu_eta - zeta / 2.0);
  return eta0 * (eta_k * (1.0 + 0.8 * nu * c * (1.0 + e)) + 0.6 * gamma);
}

double shear_critical_wavenumber(double e, double nu, double a2) {
  check_cooling_restitution(e);
  // k_c does not depend on T (zeta and eta both scale as sqrt(T)); evaluate at T = 1.
  const double n = number_density(nu);
  return std::sqrt(n * cooling_rate(e, nu, 1.0, a2) / (2.0 * shear_viscosity(e, nu, 1.0, a2)));
}

double shear_critical_box_length(double e, double nu, double a2) {
  return 2.0 * std::numbers::pi / shear_critical_wavenumber(e, nu, a2);
}

double shear_mode_growth_rate(double e, double nu, double temperature, double a2, double k) {
  const double n = number_density(nu);
  return cooling_rate(e, nu, temperature, a2) -
         2.0 * shear_viscosity(e, nu, temperature, a2) * k * k / n;
}

}  // namespace grangas::theory
