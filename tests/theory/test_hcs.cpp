// tests/theory/test_hcs.cpp — the homogeneous cooling state theory of theory/hcs.hpp against
// hand-computed values, the exact collision moments (the numerator check of docs/theory.md,
// as for Eq. 12) and the elastic Enskog viscosity.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "theory/enskog.hpp"
#include "theory/hcs.hpp"
#include "theory/sonine_theory.hpp"

namespace gt = grangas::theory;

TEST(Hcs, A2HandValues) {
  // 16 (1 - e)(1 - 2e^2) / (81 - 17e + 30 (1 - e) e^2) by hand (d = 3):
  // e = 0: 16/81; e = 0.5: 4 / 76.25; e = 0.9: -0.992 / 68.13.
  EXPECT_NEAR(gt::a2_hcs(3, 0.0), 16.0 / 81.0, 1e-15);
  EXPECT_NEAR(gt::a2_hcs(3, 0.5), 4.0 / 76.25, 1e-15);
  EXPECT_NEAR(gt::a2_hcs(3, 0.9), -0.992 / 68.13, 1e-15);
  // d = 2: 16 (1 - e)(1 - 2e^2) / (57 - 25e + 30 (1 - e) e^2); e = 0: 16/57.
  EXPECT_NEAR(gt::a2_hcs(2, 0.0), 16.0 / 57.0, 1e-15);
  EXPECT_EQ(gt::a2_hcs(3, 1.0), 0.0);
  EXPECT_NEAR(gt::a2_hcs(3, gt::kA2Crossover), 0.0, 1e-15);
  EXPECT_THROW(gt::a2_hcs(4, 0.5), grangas::InputError);
}

TEST(Hcs, SameNumeratorAsDrivenA2) {
  // The driven and cooling a2 differ only in the denominator: their ratio is D_driven / D_hcs.
  for (double e : {0.1, 0.3, 0.5, 0.8, 0.95}) {
    const double dd = 73 + 56 * 3 - 24 * e * 3 - 105 * e + 30 * (1 - e) * e * e;
    const double dh = 81 - 17 * e + 30 * (1 - e) * e * e;
    EXPECT_NEAR(gt::a2_hcs(3, e) / gt::a2_hs(3, e), dd / dh, 1e-12) << e;
  }
}

TEST(Hcs, FirstSonineFromExactMoments) {
  // The <c^4> balance of the HCS with a3 = 0 and the moments linear in a2 solves to a2_hcs:
  // this checks the numerator (1 - e)(1 - 2e^2) against the quadrature of sonine_a3.
  for (double e : {0.0, 0.3, 0.5, 0.9}) {
    const gt::CollisionMoments m = gt::collision_moments(gt::CollisionKernel::HardSpheres, e);
    const double r0 = m.mu4.c0 - 5.0 * m.mu2.c0;
    const double r2 = m.mu4.c_a2 - 5.0 * (m.mu2.c_a2 + m.mu2.c0);
    EXPECT_NEAR(-r0 / r2, gt::a2_hcs(3, e), 1e-12) << e;
  }
}

TEST(Hcs, TwoTermSolvesLinearisedBalances) {
  for (double e : {0.0, 0.2, 0.5, 0.9}) {
    const gt::SonineTwoTerm s = gt::hcs_two_term_linear(e);
    const gt::CollisionMoments m = gt::collision_moments(gt::CollisionKernel::HardSpheres, e);
    // The residuals vanish up to the neglected second-order terms, O(a^2) ~ 1e-2 of mu2.
    EXPECT_LT(std::abs(gt::hcs_residual_c4(m, s.a2, s.a3)), 0.05 * m.mu2.c0) << e;
    EXPECT_LT(std::abs(gt::hcs_residual_c6(m, s.a2, s.a3)), 0.5 * m.mu2.c0) << e;
  }
  // Near-elastic, a3 is a correction of relative order a: the two-term a2 stays within 20 % of
  // the first-Sonine value for e >= 1/2 (e = 0.5: 0.0450 against 0.0525). At strong
  // dissipation a3 grows to the size of a2 (e = 0: a2 = 0.121, a3 = -0.130 against the
  // first-Sonine 0.198), the breakdown of the Sonine expansion of the HCS (Brilliantov &
  // Poschel, EPL 74, 424 (2006)).
  for (double e : {0.5, 0.8, 0.9, 0.95})
    EXPECT_NEAR(gt::hcs_two_term_linear(e).a2, gt::a2_hcs(3, e), 0.2 * std::abs(gt::a2_hcs(3, e)))
        << e;
  const gt::SonineTwoTerm s0 = gt::hcs_two_term_linear(0.0);
  EXPECT_GT(std::abs(s0.a3), 0.5 * s0.a2);
  EXPECT_LT(s0.a2, 0.75 * gt::a2_hcs(3, 0.0));
}

TEST(Hcs, HaffLaw) {
  // e = 0.9, nu = 0.05, T0 = 1, a2 = a2_hcs: zeta = (1 - e^2) 4 n chi sqrt(pi) / 3 (1 + 3a2/16)
  // and t0 = 2 / zeta = 41.12868439851258 (hand/python value), gamma = zeta / omega =
  // (1 - e^2)/3 (1 + 3a2/16) / (1 - a2/16) = 0.06310300328484277.
  const double a2 = gt::a2_hcs(3, 0.9);
  const gt::HaffLaw h = gt::haff_law(0.9, 0.05, 1.0, a2);
  EXPECT_NEAR(h.t0, 41.12868439851258, 1e-10);
  EXPECT_NEAR(h.gamma, 0.06310300328484277, 1e-14);
  EXPECT_DOUBLE_EQ(h.temperature(h.t0), 0.25);
  // The two clocks agree: T(t) = T(c(t)).
  for (double t : {1.0, 10.0, 100.0, 1000.0}) {
    EXPECT_NEAR(h.temperature(t), h.temperature_at_collisions(h.collisions_at_time(t)),
                1e-12 * h.temperature(t));
  }
  // t0 scales as 1 / sqrt(T0).
  EXPECT_NEAR(gt::haff_law(0.9, 0.05, 4.0, a2).t0, h.t0 / 2.0, 1e-12);
  EXPECT_THROW(gt::haff_law(1.0, 0.05, 1.0, 0.0), grangas::InputError);
}

TEST(Hcs, ShearViscosityElasticLimit) {
  // e = 1, a2 = 0: Enskog eta / eta0 = (1/chi)(1 + 8 nu chi / 5)^2 + 768 nu^2 chi / (25 pi).
  for (double nu : {0.01, 0.1, 0.3}) {
    const double c = gt::chi(nu), pi = std::numbers::pi;
    const double eta0 = 5.0 / 16.0 / std::sqrt(pi);
    const double want = (1 / c) * std::pow(1 + 1.6 * nu * c, 2) + 768 * nu * nu * c / (25 * pi);
    EXPECT_NEAR(gt::shear_viscosity(1.0, nu, 1.0, 0.0) / eta0, want, 1e-13) << nu;
  }
  // eta ~ sqrt(T).
  EXPECT_NEAR(gt::shear_viscosity(0.8, 0.1, 4.0, 0.0), 2 * gt::shear_viscosity(0.8, 0.1, 1.0, 0.0),
              1e-14);
}

TEST(Hcs, CriticalBoxLength) {
  // Hand (python) values of L_c = 2 pi sqrt(2 eta / (n zeta)) with the formulas of hcs.hpp.
  EXPECT_NEAR(gt::shear_critical_box_length(0.9, 0.05, gt::a2_hcs(3, 0.9)), 57.33095719022196,
              1e-9);
  EXPECT_NEAR(gt::shear_critical_box_length(0.8, 0.1, gt::a2_hcs(3, 0.8)), 20.692560721992514,
              1e-9);
  // The growth rate changes sign at k_c.
  const double kc = gt::shear_critical_wavenumber(0.8, 0.1, 0.0);
  EXPECT_GT(gt::shear_mode_growth_rate(0.8, 0.1, 1.0, 0.0, 0.9 * kc), 0.0);
  EXPECT_LT(gt::shear_mode_growth_rate(0.8, 0.1, 1.0, 0.0, 1.1 * kc), 0.0);
  EXPECT_NEAR(gt::shear_mode_growth_rate(0.8, 0.1, 1.0, 0.0, kc), 0.0, 1e-14);
}

TEST(Hcs, ShearViscosityIsGarzoDuftyInTheirNotation) {
  // Garzo & Dufty, PRE 59, 5895 (1999), first Sonine approximation, written with their HCS
  // cumulant c* = 2 a2 (f = f_M [1 + (c*/4)(c^4 - 5c^2 + 15/4)], c = v / sqrt(2T)) exactly as
  // MFIX's GD_99 model transcribes it (model/calc_mu_s.f, gt_pde_gd_99):
  //   zeta* = (5/12) chi (1 - e^2)(1 + 3c*/32),  nu_eta* = chi (1 - (1-e)^2/4)(1 - c*/64),
  //   gamma* = (4/5)(32/pi) nu^2 chi (1+e)(1 - c*/32),
  //   eta_k* = (1 - (2/5)(1+e)(1-3e) nu chi) / (nu_eta* - zeta*/2),
  //   eta* = eta_k* (1 + (4/5) nu chi (1+e)) + (3/5) gamma*,  eta0 = (5/16) sqrt(T/pi).
  const double pi = std::numbers::pi;
  for (double e : {0.3, 0.5, 0.8, 0.95}) {
    for (double nu : {0.02, 0.1, 0.2, 0.35}) {
      const double c = gt::chi(nu);
      const double cs = 32 * (1 - e) * (1 - 2 * e * e) / (81 - 17 * e + 30 * e * e * (1 - e));
      const double zeta = 5.0 / 12 * c * (1 - e * e) * (1 + 3.0 / 32 * cs);
      const double nu_eta = c * (1 - 0.25 * (1 - e) * (1 - e)) * (1 - cs / 64);
      const double gamma = 0.8 * (32 / pi) * nu * nu * c * (1 + e) * (1 - cs / 32);
      const double eta_k = (1 - 0.4 * (1 + e) * (1 - 3 * e) * nu * c) / (nu_eta - 0.5 * zeta);
      const double eta = eta_k * (1 + 0.8 * nu * c * (1 + e)) + 0.6 * gamma;
      const double eta0 = 5.0 / 16 * std::sqrt(2.5 / pi);  // at T = 2.5
      EXPECT_NEAR(gt::shear_viscosity(e, nu, 2.5, gt::a2_hcs(3, e)) / eta0, eta, 1e-12 * eta)
          << e << " " << nu;
    }
  }
}

TEST(Hcs, CriticalWavenumberDiluteLimitAndHandValues) {
  // Low density (Brey, Ruiz-Montero & Cubero, PRE 54, 3664 (1996); Brey, Dufty, Kim & Santos,
  // PRE 58, 4638 (1998)): chi -> 1 and the collisional parts vanish, eta* = 1/(nu_eta* -
  // zeta*/2), and k_c^2 = n zeta / (2 eta) with zeta = zeta* n T / eta0 gives
  //   k_c / n = (16 sqrt(pi) / 5) sqrt(zeta* (nu_eta* - zeta*/2) / 2).
  const double pi = std::numbers::pi, e = 0.5, a2 = gt::a2_hcs(3, e), nu = 1e-7;
  const double zs = 5.0 / 12 * (1 - e * e) * (1 + 3 * a2 / 16);
  const double ne = (1 - 0.25 * (1 - e) * (1 - e)) * (1 - a2 / 32);
  const double want = 16 * std::sqrt(pi) / 5 * std::sqrt(zs * (ne - zs / 2) / 2);  // 1.987464
  EXPECT_NEAR(gt::shear_critical_wavenumber(e, nu, a2) / gt::number_density(nu), want,
              1e-5 * want);  // O(nu) collisional corrections
  // Hand (python, /usr/bin/python3 with the formulas above) values used by the cooling tests:
  // the unstable box of test_cooling_instability (e = 0.5, nu = 0.2) and the dilute HCS.
  EXPECT_NEAR(gt::shear_critical_box_length(0.5, 0.2, gt::a2_hcs(3, 0.5)), 7.10161522385475, 1e-9);
  EXPECT_NEAR(gt::shear_critical_box_length(0.5, 0.02, gt::a2_hcs(3, 0.5)), 80.0205014612973, 1e-9);
}
