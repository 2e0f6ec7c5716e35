"""Free-cooling figures (docs/cooling.md) from run directories holding cooling.json:

* fig101_cooling_haff   T / T_Haff against collisions per particle (top) and T(t) with Haff's
                        law (bottom), one curve per cooling run;
* fig102_cooling_a2     a2(c) with the HCS theory (first Sonine, two-term) and the a2 of DSMC
                        cooling runs (summary.json with protocol "cooling") among the inputs;
* fig103_cooling_modes  shear and longitudinal mode temperatures over T_Haff and the densest
                        coarse cell over the mean, against collisions per particle.

Numbers above 100 keep them apart from the paper's figures."""
import json
from pathlib import Path

import numpy as np

from grangas_plots.recorder import CannotDraw, Recorder

_DEPTH = 3


def discover_cooling(paths):
    """(cooling runs [(path, cooling.json dict)], DSMC cooling summaries [(path, dict)])."""
    cool, dsmc = [], []

    def visit(d, depth):
        d = Path(d)
        if (d / "cooling.json").is_file():
            try:
                cool.append((d, json.loads((d / "cooling.json").read_text())))
            except ValueError:
                pass
        elif (d / "summary.json").is_file():
            try:
                s = json.loads((d / "summary.json").read_text())
            except ValueError:
                s = {}
            if s.get("protocol") == "cooling" and str(s.get("method", "")).lower() == "dsmc":
                dsmc.append((d, s))
        elif depth > 0 and d.is_dir():
            for sub in sorted(p for p in d.iterdir() if p.is_dir()):
                visit(sub, depth - 1)

    for p in paths:
        visit(p, _DEPTH)
    return cool, dsmc


def _label(path, j):
    c = j["config"]["system"]
    return f"{Path(path).name}: e = {c['restitution']}, N = {c['n_particles']}"


def fig101_haff(rec, cool, dsmc):
    if not cool:
        raise CannotDraw("no cooling run (cooling.json)")
    fig, (a, b) = rec.figure(2, 1, size=(6.4, 7.2))
    for path, j in cool:
        s = j["series"]
        c = np.asarray(s["collisions_per_particle"])
        ratio = np.asarray(s["temperature"]) / np.asarray(s["haff_temperature"])
        ref = str(Path(path) / "cooling.json")
        rec.data(a, c, ratio, label=_label(path, j), x_from=[ref + ":series.collisions_per_particle"],
                 y_from=[ref + ":series.temperature / series.haff_temperature"], linestyle="-",
                 marker=".")
        t = np.asarray(s["time"])
        rec.data(b, t[1:], np.asarray(s["temperature"])[1:], label=_label(path, j),
                 x_from=[ref + ":series.time"], y_from=[ref + ":series.temperature"], panel=1,
                 marker=".")
        rec.curve(b, t[1:], np.asarray(s["haff_temperature"])[1:], label="Haff's law",
                  formula="T0 / (1 + t/t0)^2, t0 = 2/zeta(T0) (Enskog, HCS a2)", panel=1,
                  color="k", linewidth=0.8)
        dep = j["analysis"].get("haff_departure_collisions")
        if dep is not None:
            a.axvline(dep, color="r", linestyle=":", linewidth=0.8)
            rec.note(f"{Path(path).name}: left Haff's law (|T/T_Haff - 1| > "
                     f"{j['analysis']['haff_tolerance']}) at c = {dep:.3g}")
    a.axhline(1.0, color="k", linewidth=0.8)
    a.set_xscale("symlog", linthresh=0.1)
    a.set_xlim(left=0)
    a.set_xlabel("collisions per particle")
    a.set_ylabel("T / T_Haff")
    a.legend(fontsize=7)
    b.set_xscale("log")
    b.set_yscale("log")
    b.set_xlabel("t")
    b.set_ylabel("T")


def fig102_a2(rec, cool, dsmc):
    if not cool:
        raise CannotDraw("no cooling run (cooling.json)")
    fig, ax = rec.figure()
    for path, j in cool:
        s = j["series"]
        ref = str(Path(path) / "cooling.json")
        rec.data(ax, s["collisions_per_particle"], s["a2"], label=_label(path, j),
                 x_from=[ref + ":series.collisions_per_particle"], y_from=[ref + ":series.a2"],
                 marker=".")
    th = cool[0][1]["theory"]
    cmax = max(max(j["series"]["collisions_per_particle"]) for _, j in cool)
    xs = np.array([0.1, max(cmax, 1.0)])
    rec.curve(ax, xs, [th["a2_hcs"]] * 2, label="HCS, first Sonine (van Noije-Ernst)",
              formula="16(1-e)(1-2e^2)/(81-17e+30(1-e)e^2)", color="k")
    rec.curve(ax, xs, [th["a2_hcs_two_term"]] * 2, label="HCS, two-term Sonine",
              formula="theory/hcs.hpp hcs_two_term_linear", color="k", linestyle="--")
    for path, s in dsmc:
        a2, se = s["sonine"]["a2"]["mean"], s["dsmc"]["sonine_standard_error"].get("a2", 0.0)
        ax.axhspan(a2 - se, a2 + se, color="C3", alpha=0.3)
        rec.curve(ax, xs, [a2] * 2, label=f"DSMC scaling state ({Path(path).name})",
                  kind="data", formula=str(Path(path) / "summary.json") + ":sonine.a2.mean",
                  color="C3")
    if not dsmc:
        rec.note("no DSMC cooling run among the inputs (grangas dsmc --set run.protocol=cooling)")
    ax.set_xscale("log")
    ax.set_xlabel("collisions per particle")
    ax.set_ylabel("a2")
    ax.legend(fontsize=7)


def fig103_modes(rec, cool, dsmc):
    if not cool:
        raise CannotDraw("no cooling run (cooling.json)")
    fig, (a, b) = rec.figure(2, 1, size=(6.4, 7.2), sharex=True)
    for path, j in cool:
        s = j["series"]
        ref = str(Path(path) / "cooling.json")
        c = np.asarray(s["collisions_per_particle"])
        th = np.asarray(s["haff_temperature"])
        for key, style in (("shear_temperature", "-"), ("longitudinal_temperature", "--")):
            rec.data(a, c, np.asarray(s[key]) / th, label=f"{key.split('_')[0]}, {_label(path, j)}",
                     x_from=[ref + ":series.collisions_per_particle"],
                     y_from=[ref + f":series.{key} / series.haff_temperature"], linestyle=style,
                     marker=".", transform="positive")
        rec.data(b, c, s["density_contrast"], label=_label(path, j), panel=1,
                 x_from=[ref + ":series.collisions_per_particle"],
                 y_from=[ref + ":series.density_contrast"], linestyle="-", marker=".")
        stable = "stable" if j["theory"]["shear_stable"] else "unstable"
        rec.note(f"{Path(path).name}: L = {j['theory']['box_length']:.4g}, L_c = "
                 f"{j['theory']['shear_critical_box_length']:.4g} (shear mode {stable}); shear "
                 f"departure at c = {j['analysis'].get('shear_departure_collisions')}")
    a.axhline(1.0, color="k", linewidth=0.8)
    a.set_yscale("log")
    a.set_ylabel("mode temperature / T_Haff (k = 2 pi / L)")
    a.legend(fontsize=7)
    b.set_xscale("symlog", linthresh=0.1)
    b.set_xlim(left=0)
    b.set_xlabel("collisions per particle")
    b.set_ylabel("densest coarse cell / mean")


COOLING_FIGURES = [
    (101, "cooling_haff", "free cooling: T against Haff's law", fig101_haff),
    (102, "cooling_a2", "free cooling: a2 against the HCS theory and DSMC", fig102_a2),
    (103, "cooling_modes", "free cooling: shear/longitudinal mode energies, clustering",
     fig103_modes),
]


def draw_cooling(paths, out_dir, formats, log, index):
    """Draws the cooling figures the inputs can feed into out_dir, adding entries to index."""
    import matplotlib.pyplot as plt
    cool, dsmc = discover_cooling(paths)
    if not cool:
        return 0
    for number, slug, title, draw in COOLING_FIGURES:
        rec = Recorder(number, slug, title)
        entry = {"number": number, "name": rec.stem, "title": title}
        try:
            draw(rec, cool, dsmc)
            entry["files"] = rec.save(Path(out_dir), formats)
            entry["notes"] = rec.notes
            index["drawn"].append(entry)
            log(f"drew    Fig. {number} ({rec.stem})")
        except CannotDraw as why:
            entry["reason"] = str(why)
            index["skipped"].append(entry)
        finally:
            if rec.fig is not None:
                plt.close(rec.fig)
    return len(cool)
