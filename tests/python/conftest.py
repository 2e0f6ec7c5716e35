"""Shared fixtures of the Python tests: the CLI executable and small configurations.

The runs are tiny (N = 256, 3 data sets of 5 tau): each takes well under a second, so every
comparison with the CLI is cheap enough for CI.
"""
import os
import subprocess

import h5py
import numpy as np
import pytest

import grangas

# A run small enough for CI; forcing.refine = false keeps F fixed so that an Engine can replay
# the run driver's trajectory (the log prints refined F to 6 digits only).
TINY = {"system": {"n_particles": 256, "restitution": 0.6},
        "run": {"data_sets": 3, "equilibration": 5, "data_set_interval": 5, "seed": 11},
        "measure": {"threads": 1}}


@pytest.fixture
def exe():
    path = os.environ.get("GRANGAS_EXE")
    assert path and os.access(path, os.X_OK), "GRANGAS_EXE must name the grangas executable"
    return path


@pytest.fixture
def tiny():
    return grangas.Config(TINY)


def cli(exe, *args, check=True):
    """Runs the CLI; returns the CompletedProcess (text)."""
    p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"{args}: exit {p.returncode}: {p.stderr}")
    return p


# Fields of summary.json that measure the machine, not the physics.
WALL_CLOCK = {"wall_seconds", "events_per_second", "collisions_per_second", "wall_time",
              "elapsed_seconds", "seconds"}


def strip_wall_clock(obj):
    if isinstance(obj, dict):
        return {k: strip_wall_clock(v) for k, v in obj.items()
                if k not in WALL_CLOCK and "per_second" not in k and "wall" not in k}
    if isinstance(obj, list):
        return [strip_wall_clock(v) for v in obj]
    return obj


def same_results(a, b):
    """Every dataset of results.h5 equal bit for bit (NaN = NaN), wall-clock attrs aside."""
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        names = []
        fa.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
        for n in names:
            x, y = fa[n][()], fb[n][()]
            if isinstance(x, np.ndarray) and x.dtype.kind == "f":
                assert np.array_equal(x, y, equal_nan=True), n
            elif n != "config_toml":
                assert np.all(x == y), n
        return len(names)
