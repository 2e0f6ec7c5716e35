"""Figs. 10-11: the long-range parallel velocity correlation <v1|| v2||>/T against r/sigma
(Eq. 23-25), by e at the main density and by density at one e, with the fitted power law
B r^-(1+alpha) (Sec. IV B 1). Values are <v1|| v2||>/T = 2 <c1|| c2||> (docs/measurements.md)."""
import numpy as np
from matplotlib.ticker import NullFormatter, ScalarFormatter

from grangas import theory
from grangas_plots.common import density_note, e_label, nu_label, require, require_correlations, upto
from grangas_plots.loader import ref
from grangas_plots.recorder import COLORS, CannotDraw
from grangas_plots.selection import pick

# The paper shows r/sigma < 30 only (finite-size effects beyond).
R_MAX = 30.0
Y_LABEL = r"$\langle v_{1\parallel} v_{2\parallel}\rangle / T = 2\langle c_{1\parallel} c_{2\parallel}\rangle$"


def _power_law_amplitude(r, y, alpha, window):
    """B of B r^-(1+alpha) with alpha fixed, least squares in log over the window (y > 0)."""
    sel = (r >= window[0]) & (r <= window[1]) & (y > 0)
    if np.count_nonzero(sel) < 2:
        return None
    return float(np.exp(np.mean(np.log(y[sel]) + (1.0 + alpha) * np.log(r[sel]))))


def _draw(rec, runs, label_of):
    _, ax = rec.figure()
    for i, run in enumerate(runs):
        color = COLORS[i % len(COLORS)]
        r = run.array("correlation/r")
        lo, hi = upto(r, R_MAX)
        y = run.array("correlation/parallel/mean")
        alpha = run.number("correlation.alpha")
        text = label_of(run)
        rec.data(ax, r[lo:hi], y[lo:hi], label=text, transform="positive",
                 x_from=[ref(run, "correlation/r", start=lo, stop=hi)],
                 y_from=[ref(run, "correlation/parallel/mean", start=lo, stop=hi)],
                 color=color, marker=".", markersize=4, linestyle="-", linewidth=0.8)
        window = run.value("correlation.power_law_window", [2.0, 20.0])
        amp = _power_law_amplitude(r, y, alpha, window) if np.isfinite(alpha) else None
        if amp is not None:
            rr = np.geomspace(window[0], window[1], 50)
            rec.curve(ax, rr, amp * rr ** -(1.0 + alpha), kind="fit", color=color,
                      linestyle="--", linewidth=1.0,
                      label=rf"$\propto r^{{-(1+\alpha)}}$, $\alpha = {alpha:.2f}$",
                      formula=f"{amp:.6g} r^-(1+{alpha:.6g}) over r in {window}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    r_top = max(float(r.array("correlation/r")[-1]) for r in runs)
    ax.set_xticks([t for t in (1, 2, 3, 5, 10, 20, 30) if t <= min(R_MAX, r_top)])
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel(r"$r/\sigma$")
    ax.set_ylabel(Y_LABEL)
    ax.legend(ncol=2, fontsize=8)
    rec.note("dashed: B r^-(1+alpha) with the run's fitted alpha (summary.json correlation.alpha) "
             "over its power_law_window; only positive values can be shown on log axes; error "
             "bars omitted as in the paper")
    return ax


def fig10_long_range_by_e(rec, sel):
    runs = require_correlations(require(sel.e_sweep(), "no runs"))
    runs = pick(runs, (0.1, 0.3, 0.5, 0.7, 0.9), 5)
    _draw(rec, runs, lambda r: e_label(r))
    rec.note(density_note(runs))


def choose_density_sweep(sel, preferred=0.1):
    """The runs of the density sweep at e = preferred (the paper's 0.1) or the nearest e."""
    sweeps = sel.density_sweeps()
    if not sweeps:
        raise CannotDraw("needs runs at two or more volume fractions with the same e "
                         "(the paper: nu_0 ... 5 nu_0 at e = 0.1)")
    e = min(sweeps, key=lambda x: abs(x - preferred))
    return e, sweeps[e]


def fig11_long_range_by_density(rec, sel):
    e, runs = choose_density_sweep(sel)
    runs = require_correlations(runs)
    if len(runs) < 2:
        raise CannotDraw("needs correlations at two or more volume fractions with the same e")
    _draw(rec, runs, lambda r: nu_label(r) + f", N = {r.n_particles}")
    rec.note(f"e = {e:g}; nu_0 = {theory.NU0:.5f} (N = 95,495 in L = 105.3)")
