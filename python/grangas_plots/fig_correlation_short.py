"""Figs. 12-15: the short-range parallel velocity correlations of approaching (pre-collisional,
r12.v12 < 0) and separating (post-collisional) pairs for 1 < r/sigma < 2, and their values at the
first shell (r/sigma = 1.053) and extrapolated to contact (5th-order polynomial, r = sigma),
against e and against density."""
import numpy as np

from grangas import theory
from grangas_plots.common import density_note, e_label, require, require_correlations, upto
from grangas_plots.fig_correlation_long import Y_LABEL, choose_density_sweep
from grangas_plots.loader import ref, summary_ref
from grangas_plots.recorder import COLORS, CannotDraw
from grangas_plots.selection import pick

R_SHORT = 2.0
KINDS = {"pre": (0, "pre-collisional"), "post": (1, "post-collisional")}


def _short_range(rec, sel, kind):
    runs = require_correlations(require(sel.e_sweep(), "no runs"))
    runs = pick(runs, (0.1, 0.3, 0.5, 0.7, 0.9), 5)
    index, name = KINDS[kind]
    _, ax = rec.figure()
    for i, run in enumerate(runs):
        color = COLORS[i % len(COLORS)]
        r = run.array("correlation/r_exact")
        lo, hi = upto(r, R_SHORT)
        c = run.curve(f"correlation/{kind}")
        rec.data(ax, r[lo:hi], c.mean[lo:hi], c.std[lo:hi], label=e_label(run),
                 x_from=[ref(run, "correlation/r_exact", start=lo, stop=hi)],
                 y_from=[ref(run, f"correlation/{kind}/mean", start=lo, stop=hi)],
                 yerr_from=[ref(run, f"correlation/{kind}/std", start=lo, stop=hi)],
                 color=color, marker="o", markersize=3, linestyle="-", linewidth=0.8)
        contact = run.number(f"correlation.contact_{kind}")
        if np.isfinite(contact):
            rec.data(ax, [1.0], [contact], label=None,
                     x_from=[{"value": 1.0}], y_from=[summary_ref(run, f"correlation.contact_{kind}")],
                     color=color, marker="D", markersize=5, markerfacecolor=color)
    ax.axhline(0.0, color="0.8", linewidth=0.8)
    ax.set_xlim(0.95, R_SHORT)
    ax.set_xlabel(r"$r/\sigma$")
    ax.set_ylabel(Y_LABEL + f" ({name})")
    ax.legend()
    rec.note(density_note(runs) + f"; {name} pairs; filled diamonds at r = sigma: the "
             "5th-order polynomial extrapolation (summary.json correlation.contact_" + kind + ")")


def fig12_short_range_pre(rec, sel):
    _short_range(rec, sel, "pre")


def fig13_short_range_post(rec, sel):
    _short_range(rec, sel, "post")


def _contact_figure(rec, runs, x_of, x_from, x_scale, xlabel):
    runs = require_correlations(runs)
    _, ax = rec.figure()
    xs = [x_of(r) for r in runs]
    for kind, (index, name) in KINDS.items():
        color = COLORS[index]
        rec.data(ax, xs, [r.array(f"correlation/{kind}/mean")[0] for r in runs],
                 [r.array(f"correlation/{kind}/std")[0] for r in runs],
                 label=rf"{name}, $r/\sigma = {runs[0].array('correlation/r_exact')[0]:.3f}$",
                 x_scale=x_scale, x_from=[x_from(r) for r in runs],
                 y_from=[ref(r, f"correlation/{kind}/mean", index=0) for r in runs],
                 yerr_from=[ref(r, f"correlation/{kind}/std", index=0) for r in runs],
                 color=color, marker="o", linestyle="-")
        rec.data(ax, xs, [r.number(f"correlation.contact_{kind}") for r in runs],
                 [r.array("correlation/contact_per_set/std")[index] for r in runs],
                 label=rf"{name}, contact $r = \sigma$ (extrapolated)",
                 x_scale=x_scale, x_from=[x_from(r) for r in runs],
                 y_from=[summary_ref(r, f"correlation.contact_{kind}") for r in runs],
                 yerr_from=[ref(r, "correlation/contact_per_set/std", index=index) for r in runs],
                 color=color, marker="s", linestyle="--")
    ax.axhline(0.0, color="0.8", linewidth=0.8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(Y_LABEL)
    ax.legend(fontsize=8)
    rec.note("contact values: 5th-order polynomial through 1 < r < 2 of the mean curve; their "
             "error bars are the std of the per-data-set extrapolations (the paper gives none)")


def fig14_contact_vs_e(rec, sel):
    runs = require_correlations(require(sel.e_sweep(), "no runs"))
    if len(runs) < 2:
        raise CannotDraw("needs correlations at two or more e at one density")
    _contact_figure(rec, runs, lambda r: r.restitution, lambda r: summary_ref(r, "restitution"),
                    1.0, r"coefficient of restitution $e$")
    rec.note(density_note(runs))


def fig15_contact_vs_density(rec, sel):
    e, runs = choose_density_sweep(sel)
    runs = require_correlations(runs)
    if len(runs) < 2:
        raise CannotDraw("needs correlations at two or more volume fractions with the same e")
    _contact_figure(rec, runs, lambda r: r.volume_fraction,
                    lambda r: summary_ref(r, "volume_fraction"), 1.0 / theory.NU0,
                    r"volume fraction $\nu/\nu_0$")
    rec.note(f"e = {e:g}")
