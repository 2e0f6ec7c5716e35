"""grangas.theory.mixture: the mixture theory of ``grangas theory --species`` from Python."""
import json
import os
import subprocess

import numpy as np
import pytest

import grangas


def test_mixture_is_the_cli_report():
    # The same numbers as the CLI's --json for masses 1 and 4, sizes 1 and 2, x = 1/2.
    r = grangas.theory.mixture([(1, 1, 0.5), (2, 4, 0.5)], 0.8, 0.1)
    out = subprocess.run([os.environ["GRANGAS_EXE"], "theory", "-e", "0.8", "-n", "0.1",
                          "--species", "1:1:0.5", "--species", "2:4:0.5", "--json"],
                         check=True, capture_output=True, text=True).stdout
    cli = json.loads(out)
    assert r["cooling"]["temperature_ratio"] == cli["cooling"]["temperature_ratio"]
    assert r["heated"]["temperature_ratio"] == cli["heated"]["temperature_ratio"]


def test_temperature_ratios_limits_and_tables():
    sp = [(1, 1, 0.5), (1, 10, 0.5)]
    # e = 1: equal temperatures in the cooling state, no heated steady state.
    assert np.allclose(grangas.theory.temperature_ratios(sp, 1.0, 0.01), 1.0, atol=1e-12)
    with pytest.raises(ValueError):
        grangas.theory.temperature_ratios(sp, 1.0, 0.01, heated=True)
    cool = grangas.theory.temperature_ratios(sp, 0.8, 0.01)
    heat = grangas.theory.temperature_ratios(sp, 0.8, 0.01, heated=True)
    assert abs(0.5 * cool.sum() - 1) < 1e-12 and abs(0.5 * heat.sum() - 1) < 1e-12
    assert cool[1] > 1 > heat[1]  # the heavy species hotter in free cooling, cooler heated
    # A K x K table with every entry e is the scalar e.
    table = grangas.theory.temperature_ratios(sp, [[0.8, 0.8], [0.8, 0.8]], 0.01)
    assert np.array_equal(table, cool)
    with pytest.raises(grangas.InputError):
        grangas.theory.mixture([(1, -1, 1.0)], 0.8, 0.01)
