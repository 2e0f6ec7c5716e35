"""Is a run steady over its data sets? Block means of T, a2 (Eq. 20) and the long-range
exponent alpha of <v1|| v2||> ~ r^-(1+alpha) from the per-data-set arrays of results.h5, and the
same numbers over the data sets after a transient is discarded (docs/reproduction/README.md).

    python3 -m grangas_validation transient RUN_DIR... [--blocks 5] [--skip K] --out F.md

The summary's numbers average every data set. In the paper's 105.3 sigma box at 5 nu_0 the
slowest shear mode relaxes over ~1 / (nu_s k_min^2) ~ 10^2 collision times, longer than the
equilibration (50 collisions per particle): T and alpha drift over the first data sets, and
this table shows by how much.
"""
import math
import tomllib
from pathlib import Path

import numpy as np

from grangas import measure


def power_law(r, y, se, lo, hi):
    """(alpha, error, chi2/dof) of y = b r^-(1+alpha) on [lo, hi], weighted by 1/se^2: the fit
    of the summary (src/measure/fits.cpp, through grangas.measure)."""
    f = measure.fit_power_law(np.asarray(r, float), np.asarray(y, float), np.asarray(se, float),
                              lo, hi)
    return (f["alpha"], f["alpha_err"], f["chi2_dof"]) if f["ok"] else (math.nan, math.nan,
                                                                        math.nan)


def per_set(run_dir):
    """T, a2 and <v|| v||>(r) of every data set of a run (results.h5, read by grangas.results),
    and its fit window."""
    from grangas import results

    path = Path(run_dir) / "results.h5"
    config = tomllib.loads(results.read_config_text(path))
    window = config.get("measure", {}).get("power_law_window", [2.0, 20.0])
    son = results.read_curve(path, "sonine/orthogonality")
    out = {"T": results.read_curve(path, "thermo/temperature").per_set[:, 0],
           "a2": son.per_set[:, list(son.axis).index(2)], "window": window}
    if "correlation/parallel" in results.curve_names(path):
        par = results.read_curve(path, "correlation/parallel")
        out["r"], out["par"] = par.axis, par.per_set
    return out


def _mean_se(x):
    """Mean and its blocking standard error over data sets, as the summary reports them."""
    b = measure.blocking(np.asarray(x, float))
    return b["mean"], b["se"]


def alpha_of_sets(r, sets, window):
    """(alpha, error, chi2/dof) of the mean over data sets of the curves `sets` (M x shells),
    weighted by the std / sqrt(M) of each shell, as the summary's fit."""
    se = np.std(sets, axis=0, ddof=1) / math.sqrt(len(sets))
    return power_law(r, np.mean(sets, axis=0), se, *window)


def _alpha(d, a, b):
    if "par" not in d:
        return math.nan, math.nan, math.nan
    return alpha_of_sets(d["r"], d["par"][a:b], d["window"])


def stats(d, a, b):
    """Mean +- blocking standard error of T and a2, and the alpha fit (weighted by the
    std / sqrt(M) of each shell over the data sets, as the summary's fit), over sets [a, b)."""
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
