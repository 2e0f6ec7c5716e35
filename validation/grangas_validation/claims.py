"""The paper's quantitative statements, each checked against a table of runs
(data.Row): every function returns the table line(s) — statement, where in the
paper, the paper's value as read from it, grangas's value ± standard error, verdict — or a line
saying what the table lacks. Verdicts: "agrees" when grangas is within 2 standard errors of
the paper's value widened by how precisely the value can be read from the paper; "disagrees"
otherwise; "not resolved" when a claimed sign lies within 2 standard errors of zero, or when the
number was still drifting over the runs' data sets (the runs neither confirm nor contradict
it); "not comparable" when the runs cannot test the statement."""
import math

import numpy as np

NU0 = 95495 * math.pi / (6.0 * 105.3 ** 3)  # the paper's nu_0 (grangas.theory.NU0)
NU_MAIN = 5 * NU0                            # the e sweep's density, 21.4 %


def same(a, b, rel=5e-3):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-12)


def at(rows, e=None, nu=None, method="md"):
    return sorted((r for r in rows if r.method == method
                   and (e is None or abs(r.e - e) < 1e-6) and (nu is None or same(r.nu, nu))),
                  key=lambda r: (r.e, r.nu))


def line(statement, source, paper, value, verdict):
    return {"statement": statement, "source": source, "paper": paper, "grangas": value,
            "verdict": verdict}


def missing(statement, source, paper, what):
    return line(statement, source, paper, f"(no runs: {what})", "not comparable")


def fmt(x, se, digits=3):
    if not math.isfinite(x):
        return "—"
    return f"{x:.{digits}g} ± {se:.2g}" if math.isfinite(se) else f"{x:.{digits}g}"


def verdict(x, se, lo, hi):
    """Within [lo, hi] (the paper's value widened by its reading precision) up to 2 se."""
    if not math.isfinite(x):
        return "not comparable"
    return "agrees" if lo - 2 * se <= x <= hi + 2 * se else "disagrees"


def ratio(a, sa, b, sb):
    r = a / b
    return r, abs(r) * math.hypot(sa / a if a else 0.0, sb / b if b else 0.0)


def weighted_fit(x, y, se, degree):
    """Least squares weighted by 1/se^2: (coefficients low order first, their covariance,
    chi^2/dof)."""
    x, y, se = (np.asarray(v, dtype=float) for v in (x, y, se))
    a = np.vander(x, degree + 1, increasing=True) / se[:, None]
    coef, *_ = np.linalg.lstsq(a, y / se, rcond=None)
    cov = np.linalg.inv(a.T @ a)
    dof = max(len(x) - degree - 1, 1)
    chi2 = float(np.sum(((np.vander(x, degree + 1, increasing=True) @ coef - y) / se) ** 2))
    return coef, cov, chi2 / dof


def a2_crossover(rows):
    s, src = "a2^MD changes sign near e ≈ 0.8 (a2^HS: at 1/√2)", "Sec. IV A, Fig. 4"
    pts = [(r.e, *r.mean_se("sonine.a2")) for r in at(rows, nu=NU_MAIN)]
    for (e1, a1, s1), (e2, a2, s2) in zip(pts, pts[1:]):
        if a1 > 0 >= a2:
            ec = e1 + (e2 - e1) * a1 / (a1 - a2)
            d1, d2 = (e2 - e1) * -a2 / (a1 - a2) ** 2, (e2 - e1) * a1 / (a1 - a2) ** 2
            se = math.hypot(d1 * s1, d2 * s2)
            return line(s, src, "≈ 0.8 (read ± 0.05)", f"e = {fmt(ec, se)} (5ν₀)",
                        verdict(ec, se, 0.75, 0.85))
    return missing(s, src, "≈ 0.8", "no sign change of a2 between e points at 5ν₀")


def a2_deviation(rows):
    s, src = "a2^MD above a2^HS, more so for smaller e; up to ~40 %", "Sec. V, Figs. 4, 7"
    dev = {}
    for r in at(rows, nu=NU_MAIN):
        a, se = r.mean_se("sonine.a2")
        hs = r.num("theory.a2_hs")
        if hs > 0:  # above the crossover (a2^HS < 0 beyond 1/sqrt(2): no relative deviation)
            dev[r.e] = (a / hs - 1, se / abs(hs))
    if 0.1 not in dev:
        return missing(s, src, "~40 %", "e = 0.1 at 5ν₀")
    d, dse = dev[0.1]
    others = "; ".join(f"e = {e:g}: {100 * x:.3g} ± {100 * y:.2g} %" for e, (x, y) in
                       sorted(dev.items()) if e != 0.1 and e <= 0.5)
    return line(s + " (5ν₀)", src, "≈ 40 % at e = 0.1, 5ν₀ (read ± 10 %)",
                f"e = 0.1: {100 * d:.3g} ± {100 * dse:.2g} %" + (f" ({others})" if others else ""),
                verdict(d, dse, 0.3, 0.5))


def a4_over_a2(rows):
    s, src = "e = 0.1: a4^MD is about 30 % of a2^MD", "Sec. IV A, Fig. 5"
    r = at(rows, e=0.1, nu=NU_MAIN)
    if not r:
        return missing(s, src, "≈ 0.30", "e = 0.1 at 5ν₀")
    q, qse = ratio(*r[0].mean_se("sonine.a4"), *r[0].mean_se("sonine.a2"))
    return line(s, src, "≈ 0.30 (read ± 0.05)", f"a4/a2 = {fmt(q, qse)}", verdict(q, qse, 0.25, 0.35))


def density_slopes(rows):
    out = []
    for k, fig in ((2, "Fig. 7"), (4, "Fig. 8")):
        s = f"a{k}^MD grows with density" + (" (falls as the gas gets more dilute)" if k == 2 else "")
        for e in (0.5, 0.1):
            pts = [(r.nu, *r.mean_se(f"sonine.a{k}")) for r in at(rows, e=e)]
            pts = [p for p in pts if math.isfinite(p[1]) and p[2] > 0]
            if len(pts) < 2:
                out.append(missing(f"{s}, e = {e}", f"Sec. IV A, {fig}", "> 0", "two densities"))
                continue
            coef, cov, _ = weighted_fit(*zip(*pts), degree=1)
            slope, se = coef[1], math.sqrt(cov[1, 1])
            out.append(line(f"{s}, e = {e}", f"Sec. IV A, {fig}", "d a/dν > 0",
                            f"d a{k}/dν = {fmt(slope, se)} ({len(pts)} densities)",
                            "agrees" if slope > 2 * se else
                            "disagrees" if slope < -2 * se else "not resolved"))
    return out


def tail_exponent(rows):
    s, src = "tail ∝ exp(−A′c^{3/2}) for e ≤ 0.5, not for larger e", "Sec. IV A, Fig. 9"
    runs = [r for r in at(rows, nu=NU_MAIN) if math.isfinite(r.num("tail.beta"))]
    out = []
    for name, pick, lo, hi in (("e ≤ 0.5", lambda e: e <= 0.5 + 1e-9, 1.3, 1.7),
                               ("e ≥ 0.7", lambda e: e >= 0.7 - 1e-9, None, None)):
        sel = [r for r in runs if pick(r.e)]
        if not sel:
            out.append(missing(f"{s}: {name}", src, "β = 3/2", "runs at 5ν₀"))
            continue
        vals = ", ".join(f"{r.e:g}: {fmt(r.num('tail.beta'), r.num('tail.beta_err'))}" for r in sel)
        b = np.array([r.num("tail.beta") for r in sel])
        w = 1 / np.array([r.num("tail.beta_err") for r in sel]) ** 2
        mean, se = float(np.sum(w * b) / np.sum(w)), float(1 / math.sqrt(np.sum(w)))
        if lo is None:
            out.append(line(f"{s}: {name}", src, "β > 3/2 (closer to 2)",
                            f"β = {vals}; mean {fmt(mean, se)}",
                            "agrees" if mean > 1.5 + 2 * se else "disagrees"))
        else:
            out.append(line(f"{s}: {name}", src, "β = 3/2 (read ± 0.2)",
                            f"β = {vals}; mean {fmt(mean, se)}", verdict(mean, se, lo, hi)))
    return out


POWER = 0.05  # the largest error of alpha(second half) - alpha(first half) that tests steadiness


def alpha_range(rows):
    s, src = "long-range ⟨v∥v∥⟩ ∝ r^−(1+α), 0.2 < α < 0.3", "Sec. IV B 1, Figs. 10, 11"
    # An elastic gas has no long-range correlations at equilibrium: its fitted alpha means nothing.
    runs = [r for r in at(rows) if math.isfinite(r.num("correlation.alpha")) and r.e < 1.0]
    if not runs:
        return missing(s, src, "0.2–0.3", "correlations measured")
    vals = [(r.num("correlation.alpha"), r.num("correlation.alpha_err")) for r in runs]
    lo, hi = min(v for v, _ in vals), max(v for v, _ in vals)
    big = min(r.num("box_length") for r in runs)
    text = f"α from {lo:.3g} to {hi:.3g} over {len(runs)} runs"
    if big < 60:  # the fit window 2..20 sigma needs r << L/2: the quick boxes are 27..46 sigma
        return line(s, src, "0.2–0.3", text + f" (boxes ≥ {big:.3g}σ: too small)",
                    "not comparable")

    def inside(a, e):
        return 0.2 - 2 * e <= a <= 0.3 + 2 * e
    # Still building up? alpha of the second half of the data sets against the first. A run
    # whose table row has no halves (or no finite errors), or that shows no drift but whose
    # halves are too uncertain to show a change of the band's width at 2 sigma (POWER), counts
    # with its steadiness unknown; such runs, like drifting ones, can neither confirm nor
    # contradict.
    late, drifting, unknown, with_halves, tested, falling = [], 0, [], [], 0, 0
    for r, (a, e) in zip(runs, vals):
        a1, a2 = r.num("correlation.alpha_first_half"), r.num("correlation.alpha_second_half")
        e1, e2 = r.num("correlation.alpha_first_half_se"), r.num("correlation.alpha_second_half_se")
        if not all(math.isfinite(v) for v in (a1, a2, e1, e2)):
            late.append((r, a, e, None))
            unknown.append(r)
            continue
        tested += 1
        falling += a2 < a1
        sd = math.hypot(e1, e2)
        drift = abs(a1 - a2) > 2 * sd
        if not drift and sd > POWER:  # no drift seen, but too uncertain to exclude one
            late.append((r, a2, e2, None))
            unknown.append(r)
            continue
        drifting += drift
        late.append((r, a2, e2, drift))
        with_halves.append(a2)
    if with_halves:
        text += (f"; over the second half of the data sets {min(with_halves):.3g} to "
                 f"{max(with_halves):.3g} ({len(with_halves)} runs with per-set data), changed "
                 f"from the first half by more than 2σ in {drifting} (jackknife errors)")
    if tested:  # one run's halves may not tell, the signs over all runs can (a sign test)
        text += f"; α fell from the first half to the second in {falling} of {tested} runs"
    if unknown and tested:
        text += f"; steadiness unknown (no per-set data, or halves known to > ±{POWER:g}) for " \
            f"{len(unknown)}: " + ", ".join(
            f"e = {r.e:g}, {round(r.nu / NU0):d}ν₀" for r in unknown)
    steady = [(r, a, e) for r, a, e, d in late if d is False]
    steady_out = [(r, a, e) for r, a, e in steady if not inside(a, e)]
    if steady_out:  # a run that was steady and lies outside the band contradicts the claim
        text += "; steady and outside: " + ", ".join(
            f"e = {r.e:g}, {round(r.nu / NU0):d}ν₀: {fmt(a, e)}" for r, a, e in steady_out)
        return line(s, src, "0.2–0.3", text, "disagrees")
    if not tested:  # a table without per-set data: the summary alphas as they are
        return line(s, src, "0.2–0.3", text,
                    "agrees" if all(inside(a, e) for a, e in vals) else "disagrees")
    # Every steady run inside: agrees only if no run was drifting or of unknown steadiness.
    return line(s, src, "0.2–0.3", text,
                "agrees" if len(steady) == len(runs) else "not resolved")


def contact_values(rows):
    out = []
    r = at(rows, e=0.1, nu=NU_MAIN)
    s, src = ("pre-collisional ⟨v∥v∥⟩ reaches ~15 % of T (e = 0.1, 5ν₀; the maximum of Fig. 12 "
              "is the first shell, r = 1.053σ)", "Sec. IV B 2, Fig. 12")
    if not r or not math.isfinite(r[0].num("correlation.contact_pre")):
        return [missing(s, src, "≈ 0.15", "correlations at e = 0.1, 5ν₀")]
    r = r[0]
    f_pre, f_post = r.num("correlation.first_shell_pre"), r.num("correlation.first_shell_post")
    # The summary keeps no per-set spread of the first shell: no standard error for it.
    out.append(line(s, src, "≈ 0.15 T (read ± 0.03), taken as ⟨v v⟩/T (docs/measurements.md)",
                    f"⟨v∥v∥⟩/T = {f_pre:.3g} (⟨c∥c∥⟩ = {f_pre / 2:.3g}, the other reading)",
                    verdict(f_pre, 0.0, 0.12, 0.18)))
    q = f_post / f_pre if f_pre else math.nan
    out.append(line("post-collisional correlations more than twice the pre-collisional ones "
                    "(first shell, e = 0.1, 5ν₀)", "Sec. IV B 2, Figs. 12, 13", "post/pre > 2",
                    f"post/pre = {q:.3g}", "not comparable" if not math.isfinite(q) else
                    "agrees" if q >= 1.9 else "disagrees"))
    m = math.sqrt(max(r.sets(), 1.0))
    pre, spre = r.num("correlation.contact_pre"), r.num("correlation.contact_pre_std") / m
    post, spost = r.num("correlation.contact_post"), r.num("correlation.contact_post_std") / m
    h, hse = ratio(pre, spre, post, spost)
    out.append(line("at contact, pre-collisional correlations about half the post-collisional",
                    "Sec. V; Fig. 14", "pre/post ≈ 0.5 (read ± 0.1)",
                    f"pre/post = {fmt(h, hse)} (contact: pre {fmt(pre, spre)}, post "
                    f"{fmt(post, spost)}, ⟨v v⟩/T)", verdict(h, hse, 0.4, 0.6)))
    for name, sel, x_of, fig in (("e (at 5ν₀)", at(rows, nu=NU_MAIN), lambda x: x.e, "Fig. 14"),
                                 ("ν (at e = 0.1)", at(rows, e=0.1), lambda x: x.nu, "Fig. 15")):
        pts = [(x_of(x), x.num("correlation.contact_pre"),
                x.num("correlation.contact_pre_std") / math.sqrt(max(x.sets(), 1.0)))
               for x in sel if math.isfinite(x.num("correlation.contact_pre"))]
        s2 = f"contact correlations almost linear in {name}"
        if len(pts) < 3:
            out.append(missing(s2, f"Sec. IV B 2, {fig}", "linear", "three points"))
            continue
        _, _, chi = weighted_fit(*zip(*pts), degree=1)
        out.append(line(s2, f"Sec. IV B 2, {fig}", "linear",
                        f"pre: χ²/dof of a straight line = {chi:.3g} ({len(pts)} points)",
                        "agrees" if chi < 3 else "disagrees"))
    return out


def negative_tail(rows):
    s, src = "e = 0.9 with a2 only: f^s(c) < 0 for c > 4.1", "Sec. IV A, Fig. 6"
    r = at(rows, e=0.9, nu=NU_MAIN)
    if not r:
        return missing(s, src, "4.1", "e = 0.9 at 5ν₀")
    a, se = r[0].mean_se("sonine.a2")
    if not a < 0:
        return line(s, src, "c = 4.1", f"a2 = {fmt(a, se)} ≥ 0: never negative", "disagrees")
    # 1 + a2 S2(c^2) = 0 with S2(x) = x^2/2 - 5x/2 + 15/8 (Eq. 8): the larger root in x = c^2.
    def root(a2):
        x = (2.5 + math.sqrt(6.25 - 2 * (15 / 8 + 1 / a2))) / 1.0
        return math.sqrt(x)
    c = root(a)
    cse = abs(root(a + se) - root(a - se)) / 2
    return line(s, src, "c = 4.1 (read ± 0.1)", f"c = {fmt(c, cse)} (a2 = {fmt(a, se)})",
                verdict(c, cse, 4.0, 4.2))


PAPER_SET_CLAIMS = (a2_crossover, a2_deviation, a4_over_a2, density_slopes, tail_exponent,
                    negative_tail, alpha_range, contact_values)


def paper_set_lines(rows):
    out = []
    for claim in PAPER_SET_CLAIMS:
        got = claim(rows)
        out += got if isinstance(got, list) else [got]
    return out
