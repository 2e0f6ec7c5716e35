"""Run directories -> ``grangas.Run`` objects, and the references the sidecars keep.

A run directory (written by ``grangas run``, ``grangas dsmc`` or a sweep of either) holds
summary.json, config.toml, results.h5 and run.log; it is read by the package's own reader,
``grangas.load`` (``Run.summary``, ``Run.array``, ``Run.curve``, ``Run.method``, ...; the
layout of results.h5 is in docs/measurements.md). The kind of a run is summary.json's
``"method"`` ("md", "dsmc"); a summary without it is MD.

``discover_runs(paths)`` accepts run directories and directories containing them (a sweep, or a
``grangas reproduce`` output), searched a few levels deep, and keeps the finished ones.
"""
import os
from pathlib import Path

import grangas

# How deep discover_runs looks below a given directory for run directories.
_SEARCH_DEPTH = 3


class RunError(Exception):
    """A directory that is not a usable run (missing or unreadable files, failed run)."""


def load_finished(path):
    """The finished run in `path` (status ok, with results.h5), or RunError saying why not."""
    path = Path(path)
    try:
        run = grangas.load(path)
        summary = run.summary
    except (OSError, ValueError) as err:  # grangas.InputError is a ValueError
        raise RunError(f"{path}: {err}") from err
    if summary.get("status", "ok") != "ok":
        raise RunError(f"{path}: run status is '{summary.get('status')}'"
                       f" ({summary.get('error', 'no reason given')})")
    if not run.results_file.is_file():
        raise RunError(f"{path}: no results.h5")
    try:
        run.restitution, run.volume_fraction, run.n_particles  # what every figure needs
    except (KeyError, TypeError, ValueError) as err:
        raise RunError(f"{path}: summary.json lacks {err}") from err
    return run


def has_correlations(run):
    """True if the run measured the velocity correlations (not DSMC, not switched off)."""
    return (run.has("correlation/pre/mean") and run.has("correlation/parallel/mean")
            and bool(run.value("correlation.enabled", True)))


def ref(run, dataset, index=None, start=None, stop=None):
    """Where plotted numbers come from (the sidecar's reference): a results.h5 dataset,
    optionally one element or a slice [start, stop) of it (flattened)."""
    r = {"run": str(run.path), "dataset": dataset}
    if index is not None:
        r["index"] = int(index)
    if start is not None or stop is not None:
        r["slice"] = [int(start or 0), int(stop) if stop is not None else None]
    return r


def summary_ref(run, dotted):
    """The sidecar's reference to a summary.json entry."""
    return {"run": str(run.path), "summary": dotted}


def _run_dirs_below(root, depth):
    if (root / "summary.json").is_file():
        yield root
        return
    if depth == 0:
        return
    try:
        children = sorted(p for p in root.iterdir() if p.is_dir())
    except OSError:
        return
    for child in children:
        yield from _run_dirs_below(child, depth - 1)


def discover_runs(paths):
    """Runs found at or below each path. Returns (runs, problems): problems are strings naming
    a directory that could not be used and why. Raises RunError if a path does not exist."""
    runs, problems, seen = [], [], set()
    for p in paths:
        root = Path(p)
        if not root.is_dir():
            raise RunError(f"'{p}' is not a directory")
        for d in _run_dirs_below(root, _SEARCH_DEPTH):
            key = os.path.realpath(d)
            if key in seen:
                continue
            seen.add(key)
            try:
                runs.append(load_finished(d))
            except RunError as err:
                problems.append(f"skipped {d}: {err}")
    return runs, problems
