// theory/sonine_a3.hpp — the steady state of the white-noise-heated gas (paper Eq. 5-7) beyond the
// first Sonine correction: f(c) = f_MB(c) [1 + a2 S_2(c^2) + a3 S_3(c^2)] (Eq. 8, 10, 19 truncated
// after k = 3), for inelastic hard spheres and for pseudo-Maxwell molecules, in 3D.
//
// Offers
//   * collision_moments(kernel, e): the collisional moments mu_p, p = 2, 4, 6, of that f as the
//     exact quadratic form in (a2, a3) (Q(f, f) is bilinear), computed by a deterministic product
//     Gauss quadrature that is exact for the polynomial integrands (so to rounding, ~1e-15);
//   * two_term_linear(e) / two_term_nonlinear(e): (a2, a3) of hard spheres from the <c^4> and
//     <c^6> balances mu4 = 5 mu2 and mu6 = (105/4)(1 + a2) mu2, linearised in (a2, a3) or solved
//     with all the terms the truncated f produces;
//   * maxwell_exact(e): (a2, a3) of pseudo-Maxwell molecules, exact for that model (its moment
//     equations close), to compare with Eq. 16 (a2 = (1 - e^2)^2 / 4 to order (1 - e^2)^2).
//
// Normalisation (Brilliantov & Poschel): c = v / sqrt(2T), phi(c) = pi^{-3/2} exp(-c^2),
//   mu_p = - int dc1 dc2 int_{g.s > 0} ds K(g, s) phi(c1) phi(c2) w(c1) w(c2) [c1'^p - c1^p],
// g = c1 - c2, w = 1 + a2 S_2 + a3 S_3, c1' = c1 - (1 + e)/2 (g.s) s. Hard spheres: K = g.s, so
// mu2 = sqrt(2 pi)(1 - e^2)(1 + 3 a2/16 + ...). Pseudo-Maxwell: K = ⟨g⟩_MB (g.s)/|g| with
// ⟨g⟩_MB = 4/sqrt(2 pi), the same mean collision frequency as hard spheres with a Maxwellian.
// The steady-state conditions follow from d<v^p>/dt with the Fokker-Planck term F nabla_v^2:
// noise adds p(p+1) F <v^{p-2}>, collisions -K' (2T)^{p/2} mu_p; see docs/theory.md.
#pragma once

namespace grangas::theory {

// Collision kernel of the Enskog-Boltzmann operator Q(f, f) of Eq. 5.
enum class CollisionKernel {
  HardSpheres,  // rate ~ |g.s| (inelastic hard spheres)
  Maxwell,      // rate independent of |g|, same |g^.s| angular weight (pseudo-Maxwell molecules)
};

// q(a2, a3) = c0 + c_a2 a2 + c_a3 a3 + c_a2a2 a2^2 + c_a2a3 a2 a3 + c_a3a3 a3^2.
struct QuadraticForm {
  double c0 = 0, c_a2 = 0, c_a3 = 0, c_a2a2 = 0, c_a2a3 = 0, c_a3a3 = 0;
  double operator()(double a2, double a3) const {
    return c0 + c_a2 * a2 + c_a3 * a3 + c_a2a2 * a2 * a2 + c_a2a3 * a2 * a3 + c_a3a3 * a3 * a3;
  }
  double d_a2(double a2, double a3) const { return c_a2 + 2 * c_a2a2 * a2 + c_a2a3 * a3; }
  double d_a3(double a2, double a3) const { return c_a3 + c_a2a3 * a2 + 2 * c_a3a3 * a3; }
};

struct CollisionMoments {
  QuadraticForm mu2, mu4, mu6;
};

// The moments of f_MB [1 + a2 S2 + a3 S3] for restitution e in [0, 1]. `nodes` sets the
// Gauss rules (n^3 centre-of-mass points, n relative speeds, n impact angles); the default 12
// integrates every term exactly (the integrands are polynomials of degree <= 18).
CollisionMoments collision_moments(CollisionKernel kernel, double e, int nodes = 12);

// Scaled-velocity moments of the truncated f: <c^4> = (15/4)(1 + a2),
// <c^6> = (105/8)(1 + 3 a2 - a3) (exact for any f with these a2, a3; Eq. 21).
double moment_c4(double a2);
double moment_c6(double a2, double a3);

struct SonineTwoTerm {
  double a2 = 0, a3 = 0;
  bool converged = true;  // Newton converged (nonlinear only)
};

// The residuals of the white-noise steady state of a truncated f: the <c^4> balance
// mu4 - 5 mu2 and the <c^6> balance mu6 - (105/4)(1 + a2) mu2, both zero in the steady state.
double residual_c4(const CollisionMoments& m, double a2, double a3);
double residual_c6(const CollisionMoments& m, double a2, double a3);

// Hard spheres, both balances linearised in (a2, a3): a 2x2 linear system.
SonineTwoTerm two_term_linear(double e);
// Hard spheres, both balances with every term of the truncated f (quadratic in mu_p, cubic
// through (1 + a2) mu2), by Newton's method from the linear solution.
SonineTwoTerm two_term_nonlinear(double e);

// Pseudo-Maxwell molecules: mu2 does not depend on (a2, a3), mu4 is linear in a2 and mu6 linear
// in (a2, a3) (degree counting against the Sonine orthogonality), so the two balances give the
// exact a2 and a3 of this model (a2 and a3 as defined by <c^4>, <c^6>; higher a_k do not enter).
SonineTwoTerm maxwell_exact(double e);

// Cooling rate of pseudo-Maxwell molecules with the collision frequency omega (exact for any
// isotropic f): zeta = (1 - e^2) omega / 4, against (1 - e^2) omega / 3 for Maxwellian hard
// spheres (a Maxwell collision samples <g_n^2> = 3T, a hard-sphere one 4T).
double maxwell_cooling_rate(double e, double omega);

}  // namespace grangas::theory
