"""Mixture figure (docs/mixtures.md) from run directories whose summary.json has a ``species``
block of two species (``grangas dsmc`` or ``grangas run`` of a mixture):

* fig120_mixture_ratio  the temperature ratio T_heavy / T_light against e, one colour per mass
                        ratio: free cooling (left) and heated by the equal random force (right);
                        DSMC filled squares, MD open circles, the Maxwellian-approximation theory
                        (grangas.theory.temperature_ratios) as lines at each group's sizes,
                        fractions and density.

A run enters when every species entry has ``mass``, ``diameter``, ``count`` and
``temperature_ratio`` with ``mean`` and ``se`` (T_s / T with its blocking standard error). The
ratio's error bar is r sqrt((se_A/g_A)^2 + (se_B/g_B)^2): the species' errors are
anticorrelated (sum x_s g_s = 1), so it is an upper bound."""
import json
import math
from pathlib import Path

import numpy as np

from grangas import theory
from grangas_plots.recorder import CannotDraw, Recorder

_DEPTH = 3
E_GRID = np.linspace(0.5, 1.0, 101)


def _usable(summary):
    sp = summary.get("species")
    if not isinstance(sp, list) or len(sp) != 2:
        return False
    try:
        return all(float(s["mass"]) > 0 and float(s["diameter"]) > 0 and int(s["count"]) > 0
                   and s["temperature_ratio"]["mean"] is not None for s in sp) and \
            summary.get("restitution") is not None and summary.get("volume_fraction")
    except (KeyError, TypeError, ValueError):
        return False


def discover_mixtures(paths):
    """[(path, summary dict)] of the two-species runs at or below paths."""
    out = []

    def visit(d, depth):
        d = Path(d)
        if (d / "summary.json").is_file():
            try:
                s = json.loads((d / "summary.json").read_text())
            except ValueError:
                return
            if s.get("status", "ok") == "ok" and _usable(s):
                out.append((d, s))
        elif depth > 0 and d.is_dir():
            for sub in sorted(p for p in d.iterdir() if p.is_dir()):
                visit(sub, depth - 1)

    for p in paths:
        visit(p, _DEPTH)
    return out


def _point(path, s):
    """(group key, e, ratio, error, method, heated) of one run, species ordered light, heavy."""
    sp = sorted(s["species"], key=lambda x: (float(x["mass"]), float(x["diameter"])))
    light, heavy = sp
    ga, gb = (float(x["temperature_ratio"]["mean"]) for x in (light, heavy))
    sa, sb = (float(x["temperature_ratio"].get("se") or 0.0) for x in (light, heavy))
    r = gb / ga
    err = r * math.hypot(sa / ga, sb / gb)
    n = int(light["count"]) + int(heavy["count"])
    key = (round(float(heavy["mass"]) / float(light["mass"]), 6),
           round(float(heavy["diameter"]) / float(light["diameter"]), 6),
           round(int(light["count"]) / n, 4), round(float(s["volume_fraction"]), 6),
           float(light["diameter"]), float(light["mass"]))
    heated = s.get("protocol", "steady") != "cooling"
    return key, float(s["restitution"]), r, err, str(s.get("method", "md")).lower(), heated


def fig120_ratio(rec, runs):
    points = [_point(p, s) + (p,) for p, s in runs]
    if not points:
        raise CannotDraw("no two-species run with per-species temperatures")
    _, axes = rec.figure(1, 2, size=(10.5, 4.5))
    groups = sorted({pt[0] for pt in points})
    colours = ["C0", "C1", "C2", "C3", "C4", "C5"]
    for panel, (ax, heated) in enumerate(zip(axes, (False, True))):
        for gi, key in enumerate(groups):
            mr, dr, x_light, nu, d_light, m_light = key
            colour = colours[gi % len(colours)]
            species = [(d_light, m_light, x_light), (d_light * dr, m_light * mr, 1 - x_light)]
            grid = E_GRID[E_GRID < 1] if heated else E_GRID
            y = [(lambda g: g[1] / g[0])(theory.temperature_ratios(species, e, nu, heated=heated))
                 for e in grid]
            rec.curve(ax, grid, y, label=f"theory, m ratio {mr:g}, size ratio {dr:g}",
                      formula="Garzo-Dufty zeta_s, Maxwellian approximation, BMCSL chi_st; "
                      + ("m_s zeta_s gamma_s equal" if heated else "zeta_s equal"),
                      panel=panel, color=colour, linestyle="-")
            for method, marker, face in (("dsmc", "s", colour), ("md", "o", "none")):
                sel = [pt for pt in points if pt[0] == key and pt[5] == heated and pt[4] == method]
                if not sel:
                    continue
                sel.sort(key=lambda pt: pt[1])
                rec.data(ax, [pt[1] for pt in sel], [pt[2] for pt in sel],
                         [pt[3] for pt in sel], label=f"{method.upper()}, m ratio {mr:g}",
                         x_from=[{"run": str(pt[6]), "summary": "restitution"} for pt in sel],
                         y_from=[{"run": str(pt[6]), "value": pt[2],
                                  "from": "species[].temperature_ratio.mean, heavy / light"}
                                 for pt in sel],
                         panel=panel, color=colour, marker=marker, markerfacecolor=face)
        ax.axhline(1.0, color="0.8", linewidth=0.8)
        ax.set_xlabel(r"coefficient of restitution $e$")
        ax.set_ylabel(r"$T_\mathrm{heavy} / T_\mathrm{light}$")
        ax.set_title("heated (equal random force)" if heated else "free cooling")
        ax.legend(fontsize=7)
    rec.note("Theory: the Maxwellian approximation (docs/mixtures.md); error bars: an upper "
             "bound from the species' blocking standard errors.")


def draw_mixture(paths, out_dir, formats, log, index):
    """Draws the mixture figure if the inputs hold two-species runs; adds it to index."""
    import matplotlib.pyplot as plt
    runs = discover_mixtures(paths)
    if not runs:
        return 0
    rec = Recorder(120, "mixture_ratio", "temperature ratio of a binary mixture against e")
    entry = {"number": 120, "name": rec.stem, "title": rec.title}
    try:
        fig120_ratio(rec, runs)
        entry["files"] = rec.save(Path(out_dir), formats)
        entry["notes"] = rec.notes
        index["drawn"].append(entry)
        log(f"drew    Fig. 120 ({rec.stem})")
    except CannotDraw as why:
        entry["reason"] = str(why)
        index["skipped"].append(entry)
    finally:
        if rec.fig is not None:
            plt.close(rec.fig)
    return len(runs)
