"""Small helpers shared by the figure modules: labels, index ranges, the density note."""
import numpy as np

from grangas import theory
from grangas_plots.loader import has_correlations
from grangas_plots.recorder import CannotDraw


def e_label(run, with_method=False):
    text = f"$e = {run.restitution:g}$"
    return f"{run.method.upper()}, {text}" if with_method else text


def nu_label(run):
    return rf"$\nu = {run.volume_fraction / theory.NU0:.2g}\,\nu_0$"


def density_note(runs):
    """'volume fraction nu = 0.2141 (5.00 nu_0), N = 4000' for the runs of one density."""
    r = runs[0]
    ns = sorted({x.n_particles for x in runs})
    n_text = ", ".join(str(n) for n in ns)
    return (f"volume fraction nu = {r.volume_fraction:.4f} ({r.volume_fraction / theory.NU0:.2f}"
            f" nu_0), N = {n_text}, {r.method.upper()}")


def upto(axis, limit, start_at=None):
    """(start, stop) of the indices with start_at <= axis < limit (axis sorted)."""
    axis = np.asarray(axis)
    start = 0 if start_at is None else int(np.searchsorted(axis, start_at, side="left"))
    stop = int(np.searchsorted(axis, limit, side="right"))
    return start, stop


def require(runs, what, minimum=1):
    if len(runs) < minimum:
        raise CannotDraw(what)
    return runs


def require_correlations(runs):
    usable = [r for r in runs if has_correlations(r)]
    if not usable:
        raise CannotDraw("the runs have no velocity correlations "
                         "(measure.correlations = false, or a DSMC run)")
    return usable


def sonine_values(run, k):
    """(mean, std, index) of a_k from Eq. 20 (results.h5 sonine/orthogonality, k axis 1..K)."""
    ks = run.array("sonine/k")
    hit = np.nonzero(np.isclose(ks, k))[0]
    if hit.size == 0:
        return None
    i = int(hit[0])
    return (run.array("sonine/orthogonality/mean")[i],
            run.array("sonine/orthogonality/std")[i], i)
