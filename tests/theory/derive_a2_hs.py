#!/usr/bin/env python3
"""tests/theory/derive_a2_hs.py — symbolic (sympy) derivation of the first-Sonine a2 of inelastic
hard spheres (d = 3) and disks (d = 2) heated by white noise; docs/theory.md quotes its output.

Not part of ctest (needs python3-sympy, ~20 s); test_collision_moments.cpp checks the same
numerically. Run: python3 tests/theory/derive_a2_hs.py

Collisional moments mu_p = -<Delta c1^p> (Delta averaged over both partners, common prefactors
dropped) of f = phi(c) [1 + a2 S2(c^2)] to first order in a2, in centre-of-mass / relative
coordinates c1,2 = C +- g/2 with weight exp(-2 C^2 - g^2/2); then the white-noise steady state
mu4 = (d + 2) mu2 and the homogeneous cooling state mu4 = (d + 2)(1 + a2) mu2 (theory/hcs.hpp).
"""
import sympy as sp

e, a2 = sp.symbols('e a2')
g = sp.symbols('g', positive=True)
th = sp.symbols('theta', real=True)
y = sp.Symbol('y', real=True)


def s2(x, d):
    """Second Sonine polynomial of dimension d (Laguerre L^{(d/2-1)}_2)."""
    return sp.Rational(d * (d + 2), 8) - sp.Rational(d + 2, 2) * x + x**2 / 2


def gauss_moment(k):
    return sp.integrate(y**k * sp.exp(-2 * y**2), (y, -sp.oo, sp.oo))


def moments(d):
    cs = sp.symbols('C0:%d' % d, real=True)
    cm = sp.Matrix(cs)
    if d == 3:
        gv, n = sp.Matrix([0, 0, g]), sp.Matrix([sp.sin(th), 0, sp.cos(th)])
    else:
        gv, n = sp.Matrix([0, g]), sp.Matrix([sp.sin(th), sp.cos(th)])
    c1, c2 = cm + gv / 2, cm - gv / 2
    gn = (gv.T * n)[0]
    c1p, c2p = c1 - (1 + e) / 2 * gn * n, c2 + (1 + e) / 2 * gn * n
    sq = lambda v: (v.T * v)[0]
    w = 1 + a2 * (s2(sq(c1), d) + s2(sq(c2), d))
    out = {}
    for p in (0, 2, 4):
        if p == 0:
            dpsi = sp.Integer(1)  # collision frequency
        else:
            h = p // 2
            dpsi = (sq(c1p)**h + sq(c2p)**h - sq(c1)**h - sq(c2)**h) / 2
        poly = sp.Poly(sp.expand(dpsi * w), *cs)
        tot = sp.expand(sum(coef * sp.prod([gauss_moment(k) for k in mon])
                            for mon, coef in poly.terms()))
        if d == 3:
            ang = sp.integrate(sp.expand(tot * gn * sp.sin(th)) * 2 * sp.pi, (th, 0, sp.pi / 2))
            val = sp.integrate(sp.expand(ang) * 4 * sp.pi * g**2 * sp.exp(-g**2 / 2), (g, 0, sp.oo))
        else:
            ang = 2 * sp.integrate(sp.expand(tot * gn), (th, 0, sp.pi / 2))
            val = sp.integrate(sp.expand(ang) * 2 * sp.pi * g * sp.exp(-g**2 / 2), (g, 0, sp.oo))
        mu = val / sp.pi**d if p == 0 else -val / sp.pi**d
        out[p] = sp.expand(mu).coeff(a2, 0) + a2 * sp.expand(mu).coeff(a2, 1)
    return out


for d in (3, 2):
    mu = moments(d)
    ref = sp.factor(mu[2].coeff(a2, 0) / (1 - e**2))
    print(f'd = {d}   (common factor A = {ref})')
    print('  collision frequency / its Maxwell value =', sp.factor(sp.expand(mu[0] / mu[0].coeff(a2, 0))))
    print('  mu2 / A =', sp.factor(mu[2].coeff(a2, 0) / ref), '* (',
          sp.factor(sp.expand(mu[2] / mu[2].coeff(a2, 0))), ')')
    print('  mu4 / A =', sp.factor(mu[4].coeff(a2, 0) / ref), '+ a2 *',
          sp.factor(mu[4].coeff(a2, 1) / ref))
    bal = sp.expand((mu[4] - (d + 2) * mu[2]) / ref)
    print('  [mu4 - (d+2) mu2] / A =', sp.factor(bal.coeff(a2, 0)), '+ a2 *', sp.factor(bal.coeff(a2, 1)))
    sol = sp.factor(sp.solve(bal, a2)[0])
    formula = 16 * (1 - e) * (1 - 2 * e**2) / (73 + 56 * d - 24 * e * d - 105 * e + 30 * (1 - e) * e**2)
    print('  white noise a2 =', sol, '  == (1-e) formula:', sp.simplify(sol - formula) == 0,
          '  == (1-e^2) Eq. 12:', sp.simplify(sol - formula * (1 + e)) == 0)
    hcs = sp.expand((mu[4] - (d + 2) * (1 + a2) * mu[2]) / ref)
    hcs = hcs.coeff(a2, 0) + a2 * hcs.coeff(a2, 1)
    hsol = sp.factor(sp.solve(hcs, a2)[0])
    hformula = 16 * (1 - e) * (1 - 2 * e**2) / (9 + 24 * d - (41 - 8 * d) * e + 30 * (1 - e) * e**2)
    print('  cooling state a2 =', hsol, '  == theory/hcs a2_hcs:', sp.simplify(hsol - hformula) == 0)
    print('  [mu4 - (d+2)(1+a2) mu2] / A =', sp.factor(hcs.coeff(a2, 0)), '+ a2 *',
          sp.factor(hcs.coeff(a2, 1)))
