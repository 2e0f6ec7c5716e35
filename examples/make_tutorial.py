#!/usr/bin/env python3
"""Writes examples/tutorial.ipynb (unexecuted) from the cells below: edit here, then run
`python3 examples/make_tutorial.py`. tests/python/test_notebook.py executes the notebook."""
from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

CELLS = [
    ("md", """# grangas from Python: a heated granular gas in a few minutes

Smooth inelastic hard spheres heated by white noise (Moon, Shattuck & Swift, PRE 64, 031303,
2001). We run a small gas, compare its second Sonine coefficient $a_2$ with the theory (Eq. 12,
corrected), draw the speed distribution $f(c)$ against Maxwell–Boltzmann (Eq. 11), run a small
sweep over the restitution $e$, and measure our own arrays with the same samplers.
The API is described in `docs/python.md`."""),
    ("code", """import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import grangas

# The runs go to a temporary directory, removed by the last cell (or when the kernel stops).
scratch = tempfile.TemporaryDirectory(prefix="grangas-tutorial-")
work = Path(scratch.name)
print("grangas", grangas.__version__, "- runs go to", work)"""),
    ("md", """## A configuration, checked as the CLI checks it
Every key of `docs/config.md`; a bad value raises `grangas.InputError` with the CLI's message."""),
    ("code", """cfg = grangas.Config(system={"n_particles": 1000, "restitution": 0.5},
                     run={"data_sets": 10, "equilibration": 20, "data_set_interval": 5})
try:
    grangas.Config(system={"restitution": 1.5})
except grangas.InputError as err:
    print("refused:", err)
cfg"""),
    ("md", "## Run it (the run driver of `grangas run`; Ctrl-C / interrupt writes a checkpoint)"),
    ("code", """run = grangas.run(cfg, out=work / "e0.5")
s = run.summary
print(f"T = {s['temperature']} (target 1)")  # mean ± standard error: grangas.Estimate
print(f"a2 = {s['sonine']['a2']}   theory (Eq. 12, corrected): {grangas.theory.a2_hs(0.5):.4f}")
print("spread over data sets (the paper's error bars): std =", s["sonine"]["a2"]["std"])"""),
    ("md", "## The speed distribution f(c) against Maxwell–Boltzmann"),
    ("code", """f = run.curve("distribution/f")
c = np.linspace(0, 3.5, 200)
fig, ax = plt.subplots(figsize=(5, 3.5))
ax.errorbar(f.axis, f.mean, yerr=f.std, fmt="o", ms=3, label="grangas, e = 0.5")
ax.plot(c, grangas.theory.f_mb(c), label="Maxwell-Boltzmann (Eq. 11)")
ds = run.to_xarray()  # every quantity of results.h5 on one data_set dimension
ds.sel(data_set=0).distribution_f.plot(ax=ax, lw=0.8, label="data set 0")
ax.set_xlabel("c = v / sqrt(2T)"); ax.set_ylabel("f(c)"); ax.legend()
run.to_dataframe()[["time", "temperature", "thermo_pressure", "a2"]]"""),
    ("md", """## A small sweep over e
Each point is one `grangas.run`; the table is a pandas DataFrame (for `grangas sweep`
directories use `grangas.sweep_table(dir)`)."""),
    ("code", """rows = []
for e in (0.2, 0.5, 0.8):
    r = grangas.run(cfg.replace(system={"restitution": e}), out=work / f"sweep-e{e}",
                    progress=False)
    a2 = r.summary["sonine"]["a2"]
    rows.append({"e": e, "a2": a2.mean, "a2_std": a2.std, "a2_theory": grangas.theory.a2_hs(e)})
table = pd.DataFrame(rows)
ee = np.linspace(0, 1, 101)
fig, ax = plt.subplots(figsize=(5, 3.5))
ax.errorbar(table.e, table.a2, yerr=table.a2_std, fmt="o", label="grangas")
ax.plot(ee, grangas.theory.a2_hs(ee), label="Eq. 12 (corrected)")
ax.axhline(0, color="0.8"); ax.set_xlabel("e"); ax.set_ylabel("a2"); ax.legend()
table"""),
    ("md", """## Your own arrays: the engine and the samplers
`grangas.Engine` takes numpy positions and velocities; `grangas.measure` runs the samplers
behind `results.h5` on any velocities."""),
    ("code", """pos, vel = grangas.initial_state(cfg)
eng = grangas.Engine(pos, vel, box_length=cfg["system.box_length"], restitution=0.5,
                     temperature=1.0)
eng.advance_to(20 * eng.plan["collision_time"])
snap = eng.snapshot()
print("momentum", eng.momentum(), "collisions", eng.stats["collisions"])
grangas.measure.sonine(snap.velocities, order=3)"""),
    ("md", "## Clean up: the runs' temporary directory"),
    ("code", """scratch.cleanup()
print("removed", work, "-", not work.exists())"""),
]


def main():
    nb = new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nb.cells = [new_markdown_cell(src) if kind == "md" else new_code_cell(src)
                for kind, src in CELLS]
    out = Path(__file__).with_name("tutorial.ipynb")
    nbformat.write(nb, out)
    print("wrote", out)


if __name__ == "__main__":
    main()
