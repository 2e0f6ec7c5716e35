"""Is a run steady over its data sets? Block means of T, a2 (Eq. 20) and the long-range
exponent alpha of <v1|| v2||> ~ r^-(1+alpha) from the per-data-set arrays of results.h5, and the
same numbers over the data sets after a transient is discarded (docs/reproduction/README.md).

    python3 -m grangas_plots reproduction transient RUN_DIR... [--blocks 5] [--skip K] --out F.md

The summary's numbers average every data set. In the paper's 105.3 sigma box at 5 nu_0 the
slowest shear mode relaxes over ~1 / (nu_s k_min^2) ~ 10^2 collision times, longer than the
equilibration (50 collisions per particle): T and alpha drift over the first data sets, and
this table shows by how much.
"""
import math
import tomllib
from pathlib import Path

import numpy as np


def power_law(r, y, se, lo, hi):
    """(alpha, error, chi2/dof) of y = b r^-(1+alpha) on [lo, hi], weighted by 1/se^2: the
    Gauss-Newton fit of src/measure/fits.cpp (start from the log-log line of the positive
    points, error scaled by max(1, chi2/dof))."""
    m = (r >= lo) & (r <= hi) & np.isfinite(y) & np.isfinite(se) & (se > 0)
    x, y, w = np.log(r[m]), y[m], 1.0 / se[m] ** 2
    if len(y) < 3:
        return math.nan, math.nan, math.nan
    pos = y > 0
    slope, lnb = np.polyfit(x[pos], np.log(y[pos]), 1) if pos.sum() >= 2 else (-1.0, 0.0)
    p = -slope

    def rss(b, q):
        return float(np.sum(w * (y - np.exp(b - q * x)) ** 2))

    cur = rss(lnb, p)
    for _ in range(100):
        mod = np.exp(lnb - p * x)
        j0, j1, res = mod, -mod * x, y - mod
        a00, a01, a11 = np.sum(w * j0 * j0), np.sum(w * j0 * j1), np.sum(w * j1 * j1)
        g0, g1 = np.sum(w * j0 * res), np.sum(w * j1 * res)
        det = a00 * a11 - a01 * a01
        if not det > 0:
            return math.nan, math.nan, math.nan
        d0, d1 = (a11 * g0 - a01 * g1) / det, (a00 * g1 - a01 * g0) / det
        lam, accepted = 1.0, False
        for _ in range(40):
            trial = rss(lnb + lam * d0, p + lam * d1)
            if trial <= cur:
                lnb, p, cur, accepted = lnb + lam * d0, p + lam * d1, trial, True
                break
            lam *= 0.5
        if not accepted or abs(lam * d1) < 1e-12:
            break
    mod = np.exp(lnb - p * x)
    a00, a01, a11 = np.sum(w * mod * mod), np.sum(w * mod * mod * x), np.sum(w * mod * mod * x * x)
    dof = len(y) - 2
    chi = cur / dof if dof > 0 else 0.0
    var_p = a00 / (a00 * a11 - a01 * a01) * max(1.0, chi)
    return p - 1.0, math.sqrt(var_p), chi


def per_set(run_dir):
    """T, a2 and <v|| v||>(r) of every data set of a run (results.h5), and its fit window."""
    import h5py

    run_dir = Path(run_dir)
    config = tomllib.loads((run_dir / "config.toml").read_text())
    window = config.get("measure", {}).get("power_law_window", [2.0, 20.0])
    with h5py.File(run_dir / "results.h5", "r") as f:
        son = f["sonine/orthogonality"]
        k = list(son["k"][:])
        out = {"T": f["thermo/temperature/per_set"][:, 0],
               "a2": son["per_set"][:, k.index(2)], "window": window}
        if "correlation/parallel" in f:
            out["r"] = f["correlation/parallel/r"][:]
            out["par"] = f["correlation/parallel/per_set"][:]
    return out


def _mean_se(x):
    return float(np.mean(x)), float(np.std(x, ddof=1) / math.sqrt(len(x))) if len(x) > 1 else math.nan


def _alpha(d, a, b):
    if "par" not in d:
        return math.nan, math.nan, math.nan
    c = d["par"][a:b]
    se = np.std(c, axis=0, ddof=1) / math.sqrt(len(c))
    return power_law(d["r"], np.mean(c, axis=0), se, *d["window"])


def stats(d, a, b):
    """Mean +- std/sqrt(M) of T and a2, and the alpha fit, over data sets [a, b)."""
    return {"sets": (a, b), "T": _mean_se(d["T"][a:b]), "a2": _mean_se(d["a2"][a:b]),
            "alpha": _alpha(d, a, b)}


def _pm(v, digits=4):
    return f"{v[0]:.{digits}f} ± {v[1]:.{digits}f}"


def table(run_dirs, blocks=5, skip=None):
    """Markdown: per run, the block rows and the rows of all sets and of the sets >= skip."""
    out = ["| run | data sets | T | a2 | α (χ²/dof) |", "|---|---|---|---|---|"]
    for run in run_dirs:
        d = per_set(run)
        m = len(d["T"])
        edges = [round(m * i / blocks) for i in range(blocks + 1)]
        rows = [stats(d, a, b) for a, b in zip(edges, edges[1:])]
        rows.append(stats(d, 0, m))
        if skip:
            rows.append(stats(d, skip, m))
        for s in rows:
            a, b = s["sets"]
            label = f"{a + 1}–{b}" + (" (all)" if (a, b) == (0, m) else
                                       " (steady)" if skip and (a, b) == (skip, m) else "")
            al = s["alpha"]
            alpha = "—" if not math.isfinite(al[0]) else f"{al[0]:.3f} ± {al[1]:.3f} ({al[2]:.2g})"
            out.append(f"| {Path(run).name} | {label} | {_pm(s['T'])} | {_pm(s['a2'])} | {alpha} |")
    return "\n".join(out) + "\n"
