"""Figs. 2, 3, 6, 9: the speed distribution f(c), its deviation g(c) from Maxwell-Boltzmann,
g(c) against the truncated Sonine series, and the high-energy tails of f~(c)."""
import numpy as np

from grangas import theory
from grangas_plots.common import density_note, e_label, require, sonine_values, upto
from grangas_plots.loader import ref
from grangas_plots.recorder import COLORS, CannotDraw
from grangas_plots.selection import pick, pick_pair

# Largest c shown for g(c): beyond ~3 the error "is large because it involves division by a
# very small number" (Fig. 3 caption).
G_C_MAX = 4.0
# The low-c range of the exp(-A c^2) comparison of Fig. 9.
GAUSS_WINDOW = (0.2, 1.5)


def _pair(sel):
    runs = require(pick_pair(sel.e_sweep()), "no runs")
    return runs


def fig02_distribution(rec, sel):
    runs = _pair(sel)
    _, ax = rec.figure()
    c_end = 0.0
    for i, run in enumerate(runs):
        c = run.array("distribution/c")
        f = run.curve("distribution/f")
        rec.data(ax, c, f.mean, f.std, label=e_label(run, True), x_from=[ref(run, "distribution/c")],
                 y_from=[ref(run, "distribution/f/mean")], yerr_from=[ref(run, "distribution/f/std")],
                 color=COLORS[i], markersize=4)
        c_end = max(c_end, float(c[np.nonzero(f.mean > 0)[0][-1]]) if np.any(f.mean > 0) else 0)
    cc = np.linspace(0.0, max(c_end, 3.0), 400)
    rec.curve(ax, cc, theory.f_mb(cc), label="MB, Eq. 11", formula="4/sqrt(pi) c^2 exp(-c^2)",
              color="k", linewidth=2.5, zorder=0)
    ax.set_xlabel(r"$c = v/\sqrt{2T}$")
    ax.set_ylabel(r"$f^s_{(MD)}(c)$")
    ax.set_xlim(0, min(c_end + 0.2, 4.5))
    ax.set_ylim(bottom=0)
    ax.legend()
    rec.note(density_note(runs))


def fig03_deviation(rec, sel):
    runs = _pair(sel)
    _, ax = rec.figure()
    top = 0.0
    for i, run in enumerate(runs):
        c = run.array("distribution/c")
        lo, hi = upto(c, G_C_MAX)
        g = run.curve("distribution/g")
        rec.data(ax, c[lo:hi], g.mean[lo:hi], g.std[lo:hi], label=e_label(run, True),
                 x_from=[ref(run, "distribution/c", start=lo, stop=hi)],
                 y_from=[ref(run, "distribution/g/mean", start=lo, stop=hi)],
                 yerr_from=[ref(run, "distribution/g/std", start=lo, stop=hi)],
                 color=COLORS[i], markersize=4)
        inner = c[lo:hi] < 3.0
        top = max(top, float(np.nanmax((g.mean[lo:hi] + g.std[lo:hi])[inner])))
    ax.axhline(0.0, color="0.6", linewidth=0.8)
    ax.set_xlabel(r"$c$")
    ax.set_ylabel(r"$g(c) = f^s_{(MD)}/f_{MB} - 1$")
    ax.set_xlim(0, G_C_MAX)
    ax.set_ylim(-1.05, max(0.5, min(3.0, 1.5 * top)))
    ax.legend()
    rec.note(density_note(runs) + "; g(c) by Eq. 18 with the exact bin integral of f_MB")


def fig06_sonine_series(rec, sel):
    runs = _pair(sel)
    _, axes = rec.figure(ncols=len(runs), size=(5.2 * len(runs), 4.4), sharey=True)
    axes = axes if isinstance(axes, list) else [axes]
    cc = np.linspace(0.0, G_C_MAX, 400)
    for panel, (ax, run) in enumerate(zip(axes, runs)):
        c = run.array("distribution/c")
        lo, hi = upto(c, G_C_MAX)
        g = run.array("distribution/g/mean")
        rec.data(ax, c[lo:hi], g[lo:hi], label=r"$g(c)$, MD", panel=panel,
                 x_from=[ref(run, "distribution/c", start=lo, stop=hi)],
                 y_from=[ref(run, "distribution/g/mean", start=lo, stop=hi)],
                 color="k", markersize=4)
        coeffs = {}
        for k, style in ((2, "-"), (3, "--"), (4, ":")):
            v = sonine_values(run, k)
            if v is None:
                break
            coeffs[k] = float(v[0])
            terms = " + ".join(rf"a_{j}S_{j}" for j in coeffs)
            rec.curve(ax, cc, theory.sonine_series(cc, coeffs), kind="fit", panel=panel,
                      label=rf"${terms}$ (up to $a_{k}^{{MD}}$)",
                      formula="sum_k a_k S_k(c^2), a_k = " +
                              ", ".join(f"a{j}={a:.6g}" for j, a in coeffs.items()),
                      linestyle=style, color=COLORS[k - 2])
        if len(coeffs) < 2:
            rec.note(f"{run.path}: only a2 measured (measure.sonine_order < 3)")
        ax.axhline(0.0, color="0.8", linewidth=0.8)
        ax.set_title(e_label(run, True))
        ax.set_xlabel(r"$c$")
        ax.set_xlim(0, G_C_MAX)
        top = float(np.nanmax(g[lo:hi][c[lo:hi] < 3.5])) if hi > lo else 1.0
        ax.set_ylim(-1.05, max(0.5, min(3.0, 1.4 * top)))
        ax.legend(loc="upper left")
    axes[0].set_ylabel(r"$g(c)$")
    rec.note(density_note(runs) + "; a_k from Eq. 20 (sonine/orthogonality); error bars "
             "omitted as in the paper")


def _fit_exp(c, f, power, weights=None):
    """ln f = C - A c^power by (weighted) least squares; returns (C, A)."""
    x = c ** power
    w = np.ones_like(c) if weights is None else weights
    design = np.vstack([np.ones_like(x), -x]).T * np.sqrt(w)[:, None]
    sol, *_ = np.linalg.lstsq(design, np.log(f) * np.sqrt(w), rcond=None)
    return float(sol[0]), float(sol[1])


def fig09_tails(rec, sel):
    runs = pick(require(sel.e_sweep(), "no runs"), (0.1, 0.3, 0.5, 0.9), 4)
    n = len(runs)
    ncols = 2 if n > 1 else 1
    nrows = (n + 1) // 2 if n > 1 else 1
    _, axes = rec.figure(nrows=nrows, ncols=ncols, size=(5.2 * ncols, 4.0 * nrows))
    axes = axes if isinstance(axes, list) else [axes]
    for ax in axes[n:]:
        ax.set_visible(False)
    for panel, (ax, run) in enumerate(zip(axes, runs)):
        c = run.array("distribution/c")
        ft = run.curve("distribution/f_tilde")
        counts = run.array("distribution/pooled_counts/mean")
        pos = ft.mean > 0
        if not np.any(pos):
            raise CannotDraw(f"{run.path}: f~(c) is empty")
        stop = int(np.nonzero(pos)[0][-1]) + 1
        rec.data(ax, c[:stop], ft.mean[:stop], ft.std[:stop], transform="positive", panel=panel,
                 label=r"$\tilde f^s_{(MD)}(c)/\max$",
                 x_from=[ref(run, "distribution/c", stop=stop)],
                 y_from=[ref(run, "distribution/f_tilde/mean", stop=stop)],
                 yerr_from=[ref(run, "distribution/f_tilde/std", stop=stop)],
                 color="k", markersize=4)
        c_end = float(c[stop - 1]) + 0.3
        sel_g = pos & (c >= GAUSS_WINDOW[0]) & (c <= GAUSS_WINDOW[1])
        window = run.value("tail.window", [2.0, 4.0])
        sel_t = pos & (counts > 0) & (c >= window[0]) & (c <= window[1])
        if np.count_nonzero(sel_g) >= 2:
            c0, a = _fit_exp(c[sel_g], ft.mean[sel_g], 2.0)
            cc = np.linspace(0.0, c_end, 200)
            rec.curve(ax, cc, np.exp(c0 - a * cc ** 2), kind="fit", panel=panel,
                      label=rf"$\exp(-\mathcal{{A}}c^2)$, $\mathcal{{A}} = {a:.2f}$",
                      formula=f"exp({c0:.6g} - {a:.6g} c^2), fitted on c in {GAUSS_WINDOW}",
                      color=COLORS[0], linestyle="--")
        if np.count_nonzero(sel_t) >= 2:
            c1, a1 = _fit_exp(c[sel_t], ft.mean[sel_t], 1.5, counts[sel_t])
            cc = np.linspace(1.0, c_end, 200)
            rec.curve(ax, cc, np.exp(c1 - a1 * cc ** 1.5), kind="fit", panel=panel,
                      label=rf"$\exp(-\mathcal{{A}}'c^{{3/2}})$, $\mathcal{{A}}' = {a1:.2f}$",
                      formula=f"exp({c1:.6g} - {a1:.6g} c^1.5), fitted on c in {window}",
                      color=COLORS[1], linestyle="-")
        beta, beta_err = run.number("tail.beta"), run.number("tail.beta_err")
        title = e_label(run, True)
        if np.isfinite(beta):
            title += rf", tail fit $\beta = {beta:.2f} \pm {beta_err:.2f}$"
        ax.set_title(title, fontsize=10)
        ax.set_yscale("log")
        ax.set_xlim(0, c_end)
        ax.set_ylim(0.5 * float(np.min(ft.mean[pos])), 2.0)
        ax.set_xlabel(r"$c$")
        ax.set_ylabel(r"$\tilde f^s_{(MD)}(c)\,/\,\max$")
        ax.legend(loc="lower left")
    rec.note(density_note(runs) + "; A and A' are fitted constants (dashed: c in "
             f"{GAUSS_WINDOW}, solid: the tail window); beta is the run's own fit of "
             "ln f~ = C - A c^beta (summary.json tail)")
