"""grangas.sweep: the C++ sweep engine of `grangas sweep` from Python. A tiny grid (two points,
N = 256, 3 data sets) run from a dict with jobs=2 gives the CLI's table and summaries exactly;
bad input is the CLI's InputError with nothing written; a second call continues (no rerun)."""
import os

import pytest

import grangas
from conftest import cli

SPEC = {"base": {"system": {"n_particles": 256},
                 "run": {"data_sets": 3, "equilibration": 5, "data_set_interval": 5, "seed": 11},
                 "measure": {"threads": 1}, "engine": {"threads": 1}},
        "grid": {"system.restitution": [0.9, 0.5]}}


def test_sweep_from_a_dict_equals_the_cli(exe, tmp_path):
    table = grangas.sweep(SPEC, out=tmp_path / "py", jobs=2)
    spec_text = (tmp_path / "py" / "sweep.toml").read_text()
    (tmp_path / "s.toml").write_text(spec_text)
    cli(exe, "sweep", tmp_path / "s.toml", "--out", tmp_path / "cli", "-q")
    want = grangas.sweep_table(tmp_path / "cli")
    assert list(table["point"]) == ["restitution=0.9", "restitution=0.5"]
    assert list(table["status"]) == ["ok", "ok"]
    for c in want.columns:
        if "wall" in c or "per_second" in c or "seconds" in c:
            continue
        assert list(table[c].astype(str)) == list(want[c].astype(str)), c
    for p in table["point"]:
        a = (tmp_path / "py" / p / "results.h5").read_bytes()
        assert grangas.load(tmp_path / "py" / p).summary["sonine"] == \
            grangas.load(tmp_path / "cli" / p).summary["sonine"]
        assert len(a) > 0
    # The same sweep again continues the directory: nothing to run, the same table.
    again = grangas.sweep(tmp_path / "s.toml", out=tmp_path / "py")
    assert list(again["sonine.a2.mean"]) == list(table["sonine.a2.mean"])


def test_bad_sweeps_are_input_errors(tmp_path):
    bad = {"base": {"system": {"restitution": 2.0}}, "grid": {"run.seed": [1, 2]}}
    with pytest.raises(grangas.InputError, match="restitution"):
        grangas.sweep(bad, out=tmp_path / "x")
    assert not os.path.exists(tmp_path / "x")
    with pytest.raises(grangas.InputError, match="jobs"):
        grangas.sweep(SPEC, out=tmp_path / "y", jobs=0)
    with pytest.raises(grangas.InputError, match="cannot be read"):
        grangas.sweep(tmp_path / "missing.toml", out=tmp_path / "z")
