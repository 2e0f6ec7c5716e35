"""grangas.analyze: `grangas analyze` from Python (run/analyze.hpp).

The same run analyzed by the CLI and by grangas.analyze with the same measure overrides gives
the same summary.json byte for byte and the same results.h5 numbers; without overrides the
analysis re-measures the run's own numbers exactly; the Run of an analysis directory has its
config, curves and the source's trajectory; bad input raises the CLI's message.
"""
import json

import numpy as np
import pytest

import grangas
from conftest import TINY, cli, same_results


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    cfg = grangas.Config(TINY, output={"snapshots": True})
    return grangas.run(cfg, out=tmp_path_factory.mktemp("an") / "r", progress=False)


def test_analyze_matches_cli(exe, run, tmp_path):
    a = grangas.analyze(run.path, out=tmp_path / "py", speed_bin=0.2,
                        measure={"sonine_order": 6})
    cli(exe, "analyze", run.path, "--out", tmp_path / "cli", "-q",
        "--set", "measure.sonine_order=6", "--set", "measure.speed_bin=0.2")
    assert (tmp_path / "py" / "summary.json").read_text() == \
        (tmp_path / "cli" / "summary.json").read_text()
    assert same_results(tmp_path / "py" / "results.h5", tmp_path / "cli" / "results.h5") > 20
    assert isinstance(a, grangas.Run) and a.path == tmp_path / "py"
    # The Run of an analysis: its config (from results.h5), its curves, the source's frames.
    assert a.source == run.path and a.config["measure.speed_bin"] == 0.2
    assert a.config["system"] == run.config["system"]
    assert len(a.curve("distribution/f").mean) == 30  # speed_max 6 / 0.2
    assert len(a.summary["sonine"]) != len(run.summary["sonine"])  # order 6 adds a6
    assert a.universe().trajectory.n_frames == 3


def test_analyze_without_overrides_remeasures_the_run(run):
    a = grangas.analyze(run.path)  # default out: DIR/analysis
    assert a.path == run.path / "analysis"
    for key in ("sonine", "sonine_recursion", "tail", "correlation", "data_sets"):
        assert a.summary[key] == run.summary[key], key
    assert np.array_equal(a.curve("distribution/f").per_set, run.curve("distribution/f").per_set)
    assert json.loads((run.path / "summary.json").read_text()) == run.summary  # untouched


def test_bad_input_raises_the_clis_message(exe, run, tmp_path):
    cases = [((run.path,), {"restitution": 0.3}, [run.path, "--set", "measure.restitution=0.3"]),
             ((run.path,), {"speed_bin": 7.0}, [run.path, "--set", "measure.speed_bin=7.0"]),
             ((tmp_path,), {}, [tmp_path])]
    for args, keys, argv in cases:
        with pytest.raises(grangas.InputError) as err:
            grangas.analyze(*args, out=tmp_path / "x", **keys)
        p = cli(exe, "analyze", *argv, "--out", tmp_path / "x", check=False)
        assert p.returncode == 2 and p.stderr == f"grangas: error: {err.value}\n", argv
    assert not (tmp_path / "x").exists()


def test_replicas_and_missing_trajectories(tmp_path):
    # run.data_sets is the total: 4 data sets, 2 per replica
    cfg = grangas.Config(TINY, output={"snapshots": True}, run={"replicas": 2, "data_sets": 4})
    r2 = grangas.run(cfg, out=tmp_path / "r2", progress=False)
    first, second = r2.trajectory(), r2.trajectory(replica=1)
    assert len(first) == len(second) == 2
    assert not np.array_equal(first[0].velocities, second[0].velocities)  # own seeds
    assert r2.universe(replica=1).trajectory.n_frames == 2
    a = grangas.analyze(r2.path)  # both replicas, pooled in replica order as the run pools
    assert a.summary["data_sets"] == 4 and a.summary["sonine"] == r2.summary["sonine"]
    assert np.array_equal(a.trajectory(replica=1)[1].positions, second[1].positions)
    with pytest.raises(grangas.InputError, match="replicas 0 to 1"):
        r2.trajectory(replica=2)
    plain = grangas.run(TINY, out=tmp_path / "plain", progress=False)
    with pytest.raises(grangas.InputError, match="output.snapshots = true"):
        plain.universe()
