"""Fig. 110 (not one of the paper's): collisions per decade of the normal approach speed g_n/sqrt(T)
from results.h5 /collapse (docs/collapse.md), one step curve per MD run of the e sweep.

A dilute-gas collision has g_n ~ sqrt(T); near inelastic collapse (small e, high density)
recollision chains add about one collision per decade of g_n down to the round-off, which is
what makes the total collision frequency ill-defined there (docs/collapse.md). The lowest bin (g_n <
1e-13 sqrt(T), lower edge 0) cannot be drawn on a log axis and is left out."""
import numpy as np

from grangas_plots.common import density_note, e_label
from grangas_plots.loader import ref
from grangas_plots.recorder import COLORS, CannotDraw

GROUP = "collapse/approach_speed"


def fig110_approach_speed(rec, sel):
    runs = [r for r in sel.e_sweep(sel.primary) if r.has(f"{GROUP}/mean")]
    if not runs:
        raise CannotDraw("no run with an approach-speed histogram (results.h5 /collapse, "
                         "written by MD runs)")
    _, ax = rec.figure()
    for k, r in enumerate(runs):
        lo = r.array("collapse/speed_lo")
        mean = r.array(f"{GROUP}/mean")
        n = len(lo)
        rec.data(ax, lo[1:], mean[1:], label=e_label(r), transform="positive",
                 x_from=[ref(r, "collapse/speed_lo", start=1, stop=n)],
                 y_from=[ref(r, f"{GROUP}/mean", start=1, stop=n)],
                 color=COLORS[k % len(COLORS)], marker="o", markersize=4,
                 linestyle="-", drawstyle="steps-post")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"normal approach speed $g_n/\sqrt{T}$ (lower edge of the decade)")
    ax.set_ylabel("collisions per decade per data set")
    ax.legend(loc="upper left")
    rec.note(density_note(runs) + "; bin 0 (g_n < 1e-13 sqrt(T)) not drawn")
    total = [float(np.sum(r.array(f"{GROUP}/mean"))) for r in runs]
    slow = [float(np.sum(r.array(f"{GROUP}/mean")[: int(np.searchsorted(
        r.array("collapse/speed_lo"), 1e-3))])) for r in runs]
    for r, t, s in zip(runs, total, slow):
        if t > 0:
            rec.note(f"e = {r.restitution:g}: {100 * s / t:.3g} % of the collisions below "
                     f"g_n = 1e-3 sqrt(T)")
