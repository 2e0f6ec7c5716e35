"""Figs. 4, 5, 7, 8: the Sonine coefficients a_k^MD (Eq. 20) against e and against density,
with the hard-sphere (Eq. 12, corrected) and pseudo-Maxwell (Eq. 16) predictions.

Figs. 4 and 5 overlay every method present (MD, DSMC, ...): each method's e sweep at its own
main density. The other figures use the primary method (MD when present)."""
import numpy as np

from grangas import theory
from grangas_plots.common import density_note, sonine_values
from grangas_plots.loader import ref, summary_ref
from grangas_plots.recorder import COLORS, CannotDraw
from grangas_plots.selection import pick

E_GRID = np.linspace(0.0, 1.0, 201)
# Marker of each method: MD open circles as in the paper, DSMC filled squares.
METHOD_STYLE = {"md": dict(marker="o", markerfacecolor="none"),
                "dsmc": dict(marker="s", markerfacecolor="auto")}
_OTHER_STYLE = dict(marker="^", markerfacecolor="auto")


def _style(method, color):
    style = dict(METHOD_STYLE.get(method, _OTHER_STYLE))
    if style["markerfacecolor"] == "auto":
        style["markerfacecolor"] = color
    return style


def _coefficient_points(rec, ax, runs, k, x_of, x_from, x_scale=1.0, x_offset=0.0, label="",
                        color="k", **style):
    """One series: a_k (mean and std over data sets) of each run, at x_of(run)."""
    pts = [(r, sonine_values(r, k)) for r in runs]
    pts = [(r, v) for r, v in pts if v is not None]
    if not pts:
        return False
    group = f"sonine/orthogonality"
    rec.data(ax, [x_of(r) for r, _ in pts], [v[0] for _, v in pts], [v[1] for _, v in pts],
             label=label, x_scale=x_scale, x_offset=x_offset,
             x_from=[x_from(r) for r, _ in pts],
             y_from=[ref(r, f"{group}/mean", index=v[2]) for r, v in pts],
             yerr_from=[ref(r, f"{group}/std", index=v[2]) for r, v in pts],
             color=color, markersize=6, **style)
    return True


def _e_of(run):
    return run.restitution


def _e_ref(run):
    return summary_ref(run, "restitution")


def fig04_a2_vs_e(rec, sel):
    sweeps = [(m, sel.e_sweep(m)) for m in sel.methods]
    sweeps = [(m, runs) for m, runs in sweeps if runs]
    if not sweeps:
        raise CannotDraw("no runs")
    _, ax = rec.figure()
    rec.curve(ax, E_GRID, theory.a2_hs(E_GRID), label=r"$a_2^{HS}$ (inelastic hard spheres)",
              formula="a2_hs, Eq. 12 corrected", color="k", linestyle="-")
    rec.curve(ax, E_GRID, theory.a2_mm(E_GRID), label=r"$a_2^{MM}$ (pseudo-Maxwell molecules)",
              formula="a2_mm, Eq. 16", color="k", linestyle="--")
    for i, (method, runs) in enumerate(sweeps):
        color = "k" if method == "md" else COLORS[(i + 1) % len(COLORS)]
        _coefficient_points(rec, ax, runs, 2, _e_of, _e_ref, label=rf"$a_2^{{{method.upper()}}}$",
                            color=color, linestyle="none", **_style(method, color))
        rec.note(density_note(runs))
    ax.axhline(0.0, color="0.8", linewidth=0.8)
    ax.set_xlabel(r"coefficient of restitution $e$")
    ax.set_ylabel(r"$a_2$")
    ax.set_xlim(0, 1.02)
    ax.legend()


def fig05_sonine_coefficients(rec, sel):
    primary = sel.e_sweep()
    if len({round(r.restitution, 6) for r in primary}) < 2:
        raise CannotDraw(f"needs runs at two or more e at one density (found "
                         f"{len(primary)} run(s) at the main density)")
    _, ax = rec.figure()
    for m, method in enumerate(sel.methods):
        runs = sel.e_sweep(method)
        line = "-" if method == sel.primary else "--"
        for k in (2, 3, 4, 5):
            color = COLORS[k - 2]
            # Error bars of different k and methods side by side rather than on top of each other.
            offset = (k - 3.5) * 0.008 + m * 0.003
            _coefficient_points(rec, ax, runs, k, _e_of, _e_ref, x_offset=offset,
                                label=rf"$a_{k}^{{{method.upper()}}}$", color=color,
                                linestyle=line, linewidth=0.8, **_style(method, color))
        rec.note(density_note(runs))
    ax.axhline(0.0, color="0.8", linewidth=0.8)
    ax.set_xlabel(r"coefficient of restitution $e$")
    ax.set_ylabel(r"$a_k$ (Eq. 20)")
    # Scale to the means: the a_5 error bars at small e would otherwise flatten everything.
    means = np.array([v for s in rec.series if s["kind"] == "data" for v in s["y"]
                      if v is not None])
    span = max(float(np.ptp(means)), 0.02)
    ax.set_ylim(float(means.min()) - 0.35 * span, float(means.max()) + 0.35 * span)
    ax.legend(ncol=2)
    rec.note("points of different k are shifted by up to +-0.015 in e for legibility; the y "
             "range follows the means, so the largest error bars (a_5 at small e) may be cut")


def _density_figure(rec, sel, k, with_theory):
    sweeps = sel.density_sweeps()
    if not sweeps:
        raise CannotDraw("needs runs at two or more volume fractions with the same e "
                         "(the paper: nu_0 ... 5 nu_0 at e = 0.1 and 0.5)")
    chosen = pick([runs[0] for runs in sweeps.values()], (0.1, 0.5, 0.3, 0.7), 4)
    _, ax = rec.figure()
    for i, first in enumerate(chosen):
        runs = sweeps[first.restitution]
        color = COLORS[i]
        ok = _coefficient_points(rec, ax, runs, k, lambda r: r.volume_fraction,
                                 lambda r: summary_ref(r, "volume_fraction"),
                                 x_scale=1.0 / theory.NU0, label=rf"$e = {first.restitution:g}$",
                                 color=color, linestyle="-", linewidth=0.8)
        if not ok:
            raise CannotDraw(f"a_{k} not measured (measure.sonine_order < {k})")
        if with_theory:
            value = float(theory.a2_hs(first.restitution))
            x = np.array([0.0, 6.0])
            rec.curve(ax, x, np.full_like(x, value), label=rf"$a_2^{{HS}}(e = {first.restitution:g})$",
                      formula="a2_hs, Eq. 12 corrected", color=color, linestyle="--")
        rec.note(f"e = {first.restitution:g}: " + "; ".join(
            f"nu = {r.volume_fraction:.4f} (N = {r.n_particles})" for r in runs))
    nus = [r.volume_fraction / theory.NU0 for runs in sweeps.values() for r in runs]
    ax.set_xlim(0, max(nus) * 1.1 + 0.2)
    ax.axhline(0.0, color="0.8", linewidth=0.8)
    ax.set_xlabel(r"volume fraction $\nu/\nu_0$")
    ax.set_ylabel(rf"$a_{k}^{{{sel.primary.upper()}}}$")
    ax.legend()


def fig07_a2_vs_density(rec, sel):
    _density_figure(rec, sel, 2, with_theory=True)


def fig08_a4_vs_density(rec, sel):
    _density_figure(rec, sel, 4, with_theory=False)
