"""The mixture figure (fig120_mixture_ratio, docs/figures.md) from two-species run summaries:
drawn alone when only mixture runs are given, its points the summaries' T_heavy / T_light and
its theory curves grangas.theory's (1 at e = 1 in free cooling)."""
import json
import shutil

import numpy as np

import figtest

exe, work = figtest.args()
root = work / "mixture"
shutil.rmtree(root, ignore_errors=True)
# Two DSMC-like summaries (the keys `grangas dsmc` of a mixture writes), light species listed
# second to check the ordering: cooling at e = 0.8 and heated at e = 0.9, masses 1 and 4.
cases = [("cooling", 0.8, 1.14, 0.86), ("steady", 0.9, 0.98, 1.02)]
for i, (protocol, e, g_heavy, g_light) in enumerate(cases):
    d = root / f"run{i}"
    d.mkdir(parents=True)
    (d / "config.toml").write_text("")
    summary = {"method": "dsmc", "status": "ok", "restitution": e, "volume_fraction": 0.01,
               "protocol": protocol, "n_particles": 200,
               "species": [{"name": "heavy", "mass": 4, "diameter": 1, "count": 100,
                            "temperature_ratio": {"mean": g_heavy, "se": 0.001}},
                           {"name": "light", "mass": 1, "diameter": 1, "count": 100,
                            "temperature_ratio": {"mean": g_light, "se": 0.001}}]}
    (d / "summary.json").write_text(json.dumps(summary))
out = root / "figs"
figtest.run([exe, "figures", root, "--out", out, "--no-report"])
side = json.loads((out / "fig120_mixture_ratio.json").read_text())
data = [s for s in side["series"] if s["kind"] == "data"]
figtest.check(len(data) == 2, f"two DSMC series expected, got {len(data)}")
for s, (_, e, gh, gl) in zip(sorted(data, key=lambda s: s["panel"]), cases):
    figtest.check(np.isclose(s["x"][0], e) and np.isclose(s["y"][0], gh / gl),
                  f"point {s['x']}, {s['y']} is not e = {e}, {gh / gl}")
theory = [s for s in side["series"] if s["kind"] == "theory" and s["panel"] == 0]
figtest.check(np.isclose(theory[0]["y"][-1], 1.0), "the cooling theory is not 1 at e = 1")
figtest.check(theory[0]["y"][0] > 1.5, "the cooling theory at e = 0.5 should exceed 1.5 (m 1:4)")
print("mixture figure: ok")
