"""The density scan of the reproduction: a2(nu) of MD at fixed e, extrapolated to
nu -> 0 and compared with the DSMC (the homogeneous Enskog-Boltzmann equation, whose a2 does not
depend on nu) and the two-term Sonine theory (Eq. 12 and its a3 extension, docs/theory.md).

Every measured a2 is corrected for the finite-N bias of the Eq. 20 estimator: with T taken
from the same data set, a Maxwellian of N particles gives <a2> = -2/(3N + 2) (the moments of a
Beta(3/2, 3(N-1)/2) variable), -3.3e-4 at N = 2000 — a tenth of the effect in question at e = 0.5.
The extrapolation is a weighted quadratic fit of a2(nu) over the scan's densities."""
import math

import numpy as np

from grangas_validation.claims import NU0, fmt, line, weighted_fit


def finite_n_bias(n):
    return -2.0 / (3.0 * n + 2.0)


def corrected(row):
    a, se = row.mean_se("sonine.a2")
    return a - finite_n_bias(row.n), se


def scan(rows, e):
    """[(nu, a2 corrected, se)] of the MD rows at e, by nu."""
    pts = sorted((r.nu, *corrected(r)) for r in rows
                 if r.method == "md" and abs(r.e - e) < 1e-6 and math.isfinite(r.num("sonine.a2.mean")))
    return [p for p in pts if p[2] > 0]


def extrapolate(pts):
    """(a2 at nu = 0, its se, a2 at nu_0, its se, chi2/dof, coefficients) of the quadratic fit."""
    coef, cov, chi = weighted_fit(*zip(*pts), degree=2)
    g = np.array([1.0, NU0, NU0 ** 2])
    at0 = float(g @ coef)
    return coef[0], math.sqrt(cov[0, 0]), at0, math.sqrt(float(g @ cov @ g)), chi, coef


def dsmc_a2(rows, e):
    """Weighted mean of the DSMC a2 (corrected) at e, or None."""
    d = [corrected(r) for r in rows if r.method == "dsmc" and abs(r.e - e) < 1e-6]
    d = [x for x in d if math.isfinite(x[0]) and x[1] > 0]
    if not d:
        return None
    w = np.array([1 / s ** 2 for _, s in d])
    return float(np.sum(w * [a for a, _ in d]) / np.sum(w)), float(1 / math.sqrt(np.sum(w)))


def theory_a2(rows, e, key):
    vals = [r.num(f"theory.{key}") for r in rows if abs(r.e - e) < 1e-6]
    vals = [v for v in vals if math.isfinite(v)]
    return vals[0] if vals else math.nan


def density_lines(rows, theory_rows=()):
    """Table lines of the scan `rows` (MD and DSMC); theory values also from theory_rows."""
    rows_t = list(rows) + list(theory_rows)
    out = []
    for e in (0.5, 0.1):
        pts = scan(rows, e)
        if len(pts) < 4:
            continue
        a0, s0, a1, s1, chi, _ = extrapolate(pts)
        two, hs = theory_a2(rows_t, e, "a2_two_term"), theory_a2(rows_t, e, "a2_hs")
        d = dsmc_a2(rows, e)
        src = f"density scan, ν = {100 * pts[0][0]:.2g} … {100 * pts[-1][0]:.3g} % ({len(pts)} points)"
        ref = f"DSMC {fmt(*d)}" if d else "DSMC: not run"
        out.append(line(f"a2^MD(ν → 0) equals the Enskog–Boltzmann value (e = {e})", src,
                        f"a2^HS (Eq. 12) = {hs:.4g}; two-term {two:.4g}; {ref}",
                        f"{fmt(a0, s0)} (quadratic fit, χ²/dof {chi:.2g})",
                        _limit_verdict(a0, s0, d, two)))
        excess, ese = a1 / a0 - 1, abs(a1 / a0) * math.hypot(s1 / a1, s0 / a0)
        base, bse = d if d else (two, 0.0)
        vs_b, vs_se = a1 / base - 1, abs(a1 / base) * math.hypot(s1 / a1, bse / base)
        out.append(line(f"at ν₀ = 4.29 %, a2^MD deviates \"by only few percent\" from theory "
                        f"(e = {e})", "Sec. IV A, Fig. 7; " + src,
                        "a few percent",
                        f"a2(ν₀) = {fmt(a1, s1)}: {100 * excess:+.3g} ± {100 * ese:.2g} % above "
                        f"a2(ν → 0), {100 * vs_b:+.3g} ± {100 * vs_se:.2g} % vs "
                        f"{'DSMC' if d else 'two-term'}, {100 * (a1 / hs - 1):+.3g} % vs a2^HS",
                        "agrees" if abs(vs_b) <= 0.05 + 2 * vs_se else "disagrees"))
    return out


def _limit_verdict(a0, s0, d, two):
    ref, rse = d if d else (two, 0.0)
    if not math.isfinite(ref):
        return "not comparable"
    return "agrees" if abs(a0 - ref) <= 2 * math.hypot(s0, rse) else "disagrees"


def density_figure(rows, theory_rows, path):
    """a2(nu) with the fit, DSMC and theory, one panel per e; returns the path or None."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [e for e in (0.5, 0.1) if len(scan(rows, e)) >= 4]
    if not panels:
        return None
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.2), squeeze=False)
    for ax, e in zip(axes[0], panels):
        pts = scan(rows, e)
        nu, a2, se = (np.array(v) for v in zip(*pts))
        ns = sorted({int(r.n) for r in rows if r.method == "md" and abs(r.e - e) < 1e-6})
        ax.errorbar(nu / NU0, a2, yerr=se, fmt="o", mfc="none", color="C0",
                    label=f"MD, N = {', '.join(map(str, ns))} (finite-N corrected)")
        a0, s0, a1, s1, chi, coef = extrapolate(pts)
        x = np.linspace(0, nu.max(), 200)
        ax.plot(x / NU0, coef[0] + coef[1] * x + coef[2] * x ** 2, "C0-", lw=1,
                label=f"quadratic fit: a2(0) = {a0:.4f} ± {s0:.4f}")
        d = dsmc_a2(rows, e)
        if d:
            ax.errorbar([0], [d[0]], yerr=[d[1]], fmt="s", color="C3", label="DSMC")
        for key, style, name in (("a2_two_term", "k--", "two-term Sonine"),
                                 ("a2_hs", "k:", "a2^HS, Eq. 12")):
            v = theory_a2(list(rows) + list(theory_rows), e, key)
            if math.isfinite(v):
                ax.axhline(v, linestyle=style[1:], color="k", lw=1, label=name)
        ax.axvline(1.0, color="0.7", lw=0.8)
        ax.set_xlabel(r"$\nu/\nu_0$")
        ax.set_ylabel(r"$a_2$")
        ax.set_title(f"e = {e}")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120, metadata={"Software": None})
    plt.close(fig)
    return path
