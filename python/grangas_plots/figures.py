"""Draws every figure of the paper that the given runs can feed.

Writes into the output directory, per drawn figure, figNN_slug.png / .pdf / .json (the sidecar
with the plotted arrays, see recorder.py), an index figures.json (drawn, skipped with the reason,
failed) and report.html. A figure that cannot be drawn is reported by name and reason; the
others are still drawn. Exit status: 0, or 1 if a figure failed unexpectedly, or 2 if no run was
found."""
import json
import sys
import traceback
from pathlib import Path

import matplotlib.pyplot as plt

from grangas._core import core
from grangas_plots import fig_cooling, fig_mixture, report
from grangas_plots.loader import RunError, discover_runs
from grangas_plots.recorder import CannotDraw, Recorder
from grangas_plots.registry import FIGURES
from grangas_plots.selection import Selection

# The exit codes of core/exit_codes.hpp, from the compiled module (spelled nowhere else).
EXIT_OK, EXIT_FAILURE, EXIT_INPUT = core.EXIT_OK, core.EXIT_FAILURE, core.EXIT_INPUT_ERROR


def _remove_stale(out_dir, stem):
    for suffix in (".png", ".pdf", ".json"):
        (out_dir / f"{stem}{suffix}").unlink(missing_ok=True)


def _keep_earlier(out_dir, index, only):
    """With --only, the figures.json / report of an earlier call keep their other figures (as
    long as their files are still there), so a partial redraw does not lose them."""
    try:
        old = json.loads((out_dir / "figures.json").read_text())
    except (OSError, ValueError):
        return
    for key in ("drawn", "skipped", "failed"):
        for entry in old.get(key, []):
            if entry["number"] in only:
                continue
            if key == "drawn" and not all((out_dir / f).is_file()
                                          for f in entry.get("files", {}).values()):
                continue
            index[key].append(entry)
        index[key].sort(key=lambda e: e["number"])


def draw_figures(sel, out_dir, formats=("png", "pdf"), only=None, log=print):
    """Draws the figures into out_dir; returns the index dict (drawn, skipped, failed)."""
    index = {"runs": [str(r.path) for r in sel.runs], "notes": sel.notes,
             "drawn": [], "skipped": [], "failed": []}
    for spec in FIGURES:
        if only and spec.number not in only:
            continue
        rec = Recorder(spec.number, spec.slug, spec.title)
        entry = {"number": spec.number, "name": rec.stem, "title": spec.title}
        try:
            spec.draw(rec, sel)
            entry["files"] = rec.save(out_dir, formats)
            entry["notes"] = rec.notes
            index["drawn"].append(entry)
            log(f"drew    Fig. {spec.number:2d} ({rec.stem}): " +
                ", ".join(str(out_dir / f) for k, f in entry["files"].items() if k != "json"))
        except CannotDraw as why:
            entry["reason"] = str(why)
            index["skipped"].append(entry)
            _remove_stale(out_dir, rec.stem)
            log(f"skipped Fig. {spec.number:2d} ({rec.stem}): {why}")
        except Exception as err:  # a bug in one figure must not cost the others
            entry["reason"] = f"{type(err).__name__}: {err}"
            entry["traceback"] = traceback.format_exc()
            index["failed"].append(entry)
            _remove_stale(out_dir, rec.stem)
            log(f"FAILED  Fig. {spec.number:2d} ({rec.stem}): {entry['reason']}")
        finally:
            if rec.fig is not None:
                plt.close(rec.fig)
    return index


def run_figures(paths, out_dir, formats=("png", "pdf"), only=None, with_report=True,
                title=None, quiet=False):
    """The `figures` command. Returns the exit status."""
    log = (lambda *_: None) if quiet else print
    try:
        runs, problems = discover_runs(paths)
    except RunError as err:
        print(f"grangas figures: error: {err}", file=sys.stderr)
        return EXIT_INPUT
    for p in problems:
        print(f"grangas figures: {p}", file=sys.stderr)
    if not runs and (fig_cooling.discover_cooling(paths)[0]
                     or fig_mixture.discover_mixtures(paths)):
        # Only free-cooling runs (docs/cooling.md) or mixtures (docs/mixtures.md, whose DSMC
        # writes no results.h5): their figures, no paper figures.
        out_dir = Path(out_dir)
        out_dir.mkdir(parents=True, exist_ok=True)
        index = {"runs": [str(p) for p in paths], "notes": [], "drawn": [], "skipped": [],
                 "failed": [], "problems": problems}
        fig_cooling.draw_cooling(paths, out_dir, formats, log, index)
        fig_mixture.draw_mixture(paths, out_dir, formats, log, index)
        (out_dir / "figures.json").write_text(json.dumps(index, indent=1) + "\n")
        return EXIT_OK
    if not runs:
        print("grangas figures: error: no finished run (a directory with summary.json and "
              f"results.h5, status ok) found in {', '.join(map(str, paths))}", file=sys.stderr)
        return EXIT_INPUT
    sel = Selection(runs)
    for n in sel.notes:
        print(f"grangas figures: {n}", file=sys.stderr)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    log(f"{len(sel.runs)} run(s): " + ", ".join(sorted({r.method.upper() for r in sel.runs})) +
        f"; figures into {out_dir}")
    index = draw_figures(sel, out_dir, formats, only, log)
    fig_cooling.draw_cooling(paths, out_dir, formats, log, index)
    fig_mixture.draw_mixture(paths, out_dir, formats, log, index)
    if only:
        _keep_earlier(out_dir, index, only)
    index["problems"] = problems
    (out_dir / "figures.json").write_text(json.dumps(index, indent=1) + "\n")
    if with_report:
        path = report.write_report(out_dir, sel, index, title=title)
        log(f"report  {path}")
    log(f"{len(index['drawn'])} drawn, {len(index['skipped'])} skipped, "
        f"{len(index['failed'])} failed")
    return EXIT_FAILURE if index["failed"] else EXIT_OK
