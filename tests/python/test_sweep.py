"""grangas.sweep_table on a real (tiny) sweep run by the CLI: one row per grid point in grid
order, the grid values and status columns, and every number equal to the point's summary.json
and to sweep.h5's /values exactly (docs/sweep.md)."""
import math

import h5py
import numpy as np
import pytest

import grangas
from conftest import cli

SWEEP = """
[base.system]
n_particles = 256
[base.run]
data_sets = 3
equilibration = 5
data_set_interval = 5
seed = 11
[base.measure]
threads = 1
[grid]
"system.restitution" = [0.9, 0.5]
"""


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory):
    import os
    d = tmp_path_factory.mktemp("sweep")
    (d / "s.toml").write_text(SWEEP)
    cli(os.environ["GRANGAS_EXE"], "sweep", d / "s.toml", "--out", d / "out", "-q")
    return d / "out"


def flat(summary, prefix=""):
    out = {}
    for k, v in summary.items():
        if isinstance(v, dict):
            out |= flat(v, f"{prefix}{k}.")
        elif isinstance(v, bool):
            out[prefix + k] = float(v)
        elif isinstance(v, (int, float)):
            out[prefix + k] = float(v)
    return out


def test_rows_in_grid_order_with_status(sweep_dir):
    df = grangas.sweep_table(sweep_dir)
    assert list(df["point"]) == ["restitution=0.9", "restitution=0.5"]  # grid order, not sorted
    assert list(df["status"]) == ["ok", "ok"] and list(df["exit_code"]) == [0, 0]
    assert list(df["error"]) == ["", ""]  # text, not NaN
    assert df["exit_code"].dtype.kind == "i"
    assert list(df["system.restitution"]) == [0.9, 0.5]


def test_numbers_equal_summaries_and_sweep_h5(sweep_dir):
    df = grangas.sweep_table(sweep_dir)
    numeric = [c for c in df.columns if df[c].dtype.kind == "f" and c != "system.restitution"]
    assert {"temperature.mean", "sonine.a2.mean", "collision_frequency.mean"} <= set(numeric)
    for i, point in enumerate(df["point"]):
        want = flat(grangas.load(sweep_dir / point).summary)
        for c in numeric:
            if c in want and math.isfinite(want[c]):
                assert df[c][i] == want[c], (point, c)  # exact: no rounding in the table
    with h5py.File(sweep_dir / "sweep.h5", "r") as f:
        for c in numeric:
            assert np.array_equal(df[c].to_numpy(), f["values"][c][()], equal_nan=True), c
    # The two restitutions give different gases, so the comparisons above can fail.
    assert df["sonine.a2.mean"][0] != df["sonine.a2.mean"][1]


def test_not_a_sweep(tmp_path):
    with pytest.raises(grangas.InputError, match="no sweep table"):
        grangas.sweep_table(tmp_path)


def test_summary_numbers_are_the_table_columns(sweep_dir):
    # grangas.sweep.summary_numbers is the table's own flattening: a point's row holds exactly
    # its numbers (the grid value aside), and the wall-clock fields are left out of both.
    from grangas.sweep import summary_numbers
    df = grangas.sweep_table(sweep_dir)
    for i, point in enumerate(df["point"]):
        summary = grangas.load(sweep_dir / point).summary
        nums = summary_numbers(summary)
        assert nums == summary_numbers((sweep_dir / point / "summary.json").read_text())
        assert not any("wall_seconds" in k or "per_second" in k for k in nums)
        assert nums["temperature.mean"] == summary["temperature"]["mean"]
        row = {c: df[c][i] for c in df.columns if c in nums}
        assert set(row) == set(nums) - {"exit_code"}
        assert all(row[c] == nums[c] for c in row if math.isfinite(nums[c])), point
