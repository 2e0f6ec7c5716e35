"""Helpers of the figure tests: run the executable, read the sidecars of the figures and check
the plotted arrays against the run directories, read independently of grangas_plots (h5py and
json directly)."""
import json
import math
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

SKIP = 77
ALL_FIGURES = set(range(1, 16)) | {110}  # 110: approach speeds (docs/collapse.md)
NAMES = {1: "fig01_a2_theory", 2: "fig02_distribution", 3: "fig03_deviation", 4: "fig04_a2_vs_e",
         5: "fig05_sonine_vs_e", 6: "fig06_sonine_series", 7: "fig07_a2_vs_density",
         8: "fig08_a4_vs_density", 9: "fig09_tails", 10: "fig10_long_range_by_e",
         11: "fig11_long_range_by_density", 12: "fig12_short_range_pre",
         13: "fig13_short_range_post", 14: "fig14_contact_vs_e", 15: "fig15_contact_vs_density",
         110: "fig110_approach_speed"}


def args():
    if len(sys.argv) != 3:
        sys.exit(f"usage: {sys.argv[0]} GRANGAS_EXE WORK_DIR")
    return sys.argv[1], Path(sys.argv[2])


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def check(cond, message):
    if not cond:
        fail(message)


def run(cmd, expect=0):
    """Runs cmd, prints its output, checks the exit code; returns (stdout, stderr)."""
    res = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    print("$", " ".join(map(str, cmd)))
    print(res.stdout, end="")
    print(res.stderr, end="", file=sys.stderr)
    if expect is not None and res.returncode != expect:
        fail(f"exit code {res.returncode}, expected {expect}: {' '.join(map(str, cmd))}")
    return res.stdout, res.stderr


def sweep_dir(work):
    return work / "runs" / "sweep"


# --- the plotted numbers against their sources ---------------------------------------------------
class Sources:
    def __init__(self):
        self.h5, self.summary = {}, {}

    def _h5(self, run, dataset):
        key = (run, dataset)
        if key not in self.h5:
            with h5py.File(Path(run) / "results.h5", "r") as f:
                self.h5[key] = np.asarray(f[dataset][()], dtype=float).ravel()
        return self.h5[key]

    def _summary(self, run, dotted):
        if run not in self.summary:
            self.summary[run] = json.loads((Path(run) / "summary.json").read_text())
        node = self.summary[run]
        for k in dotted.split("."):
            node = node[k]
        return float("nan") if node is None else float(node)

    def resolve(self, ref):
        if "value" in ref:
            return np.array([float(ref["value"])])
        if "summary" in ref:
            return np.array([self._summary(ref["run"], ref["summary"])])
        values = self._h5(ref["run"], ref["dataset"])
        if "index" in ref:
            return values[ref["index"]:ref["index"] + 1]
        if "slice" in ref:
            a, b = ref["slice"]
            return values[a:b]
        return values

    def concat(self, refs):
        return np.concatenate([self.resolve(r) for r in refs])


def _plotted(values):
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def _same(a, b):
    return a.shape == b.shape and np.array_equal(np.isnan(a), np.isnan(b)) and \
        np.allclose(a[~np.isnan(a)], b[~np.isnan(b)], rtol=1e-12, atol=0)


def verify_sidecar(path, sources):
    """Every data series of a sidecar equals its sources; returns the number of data series."""
    side = json.loads(Path(path).read_text())
    n = 0
    for s in side["series"]:
        if s["kind"] != "data":
            continue
        n += 1
        where = f"{path.name}: series '{s['label']}'"
        x = sources.concat(s["x_from"]) * s.get("x_scale", 1.0) + s.get("x_offset", 0.0)
        check(_same(_plotted(s["x"]), x), f"{where}: x differs from its source")
        y = sources.concat(s["y_from"])
        if s.get("transform") == "positive":
            y = np.where(y > 0, y, np.nan)
        check(_same(_plotted(s["y"]), y), f"{where}: y differs from its source")
        if s.get("yerr_from"):
            err = np.where(np.isfinite(y), sources.concat(s["yerr_from"]), np.nan)
            check(_same(_plotted(s["yerr"]), err), f"{where}: yerr differs from its source")
        check(np.count_nonzero(np.isfinite(_plotted(s["y"]))) > 0, f"{where}: nothing plotted")
    return side, n


def check_figures(out, expected_drawn, stdout):
    """The drawn figures have PNG, PDF and a verified sidecar; the others are reported by name
    with a reason and have no files. Returns the figures.json index."""
    index = json.loads((out / "figures.json").read_text())
    drawn = {e["number"] for e in index["drawn"]}
    check(not index["failed"], f"figures failed: {index['failed']}")
    check(drawn == set(expected_drawn),
          f"drawn {sorted(drawn)}, expected {sorted(expected_drawn)}")
    sources = Sources()
    for number in sorted(ALL_FIGURES):
        stem = NAMES[number]
        png, pdf, side = (out / f"{stem}.{x}" for x in ("png", "pdf", "json"))
        if number in expected_drawn:
            check(png.is_file() and png.stat().st_size > 5000, f"{png} missing or tiny")
            check(pdf.is_file() and pdf.read_bytes()[:5] == b"%PDF-", f"{pdf} missing")
            check(png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", f"{png} is not a PNG")
            _, n = verify_sidecar(side, sources)
            check(n > 0 or number == 1, f"{side.name}: no data series")
            check(f"drew    Fig. {number:2d} ({stem})" in stdout, f"Fig. {number} not reported")
        else:
            check(not png.exists() and not pdf.exists(), f"{stem} drawn although not drawable")
            line = next((l for l in stdout.splitlines()
                         if l.startswith(f"skipped Fig. {number:2d} ({stem}): ")), None)
            check(line is not None and len(line.split("): ", 1)[1]) > 10,
                  f"Fig. {number} ({stem}) not reported as skipped with a reason")
    return index
