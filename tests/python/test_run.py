"""grangas.run / resume / load: the CLI's run driver from Python.

The same config and seed give the same summary.json (apart from wall-clock fields) and the same
results.h5 numbers from grangas.run as from `grangas run`; Ctrl-C (SIGINT from outside) writes a
checkpoint and raises KeyboardInterrupt, and grangas.resume finishes the run bit for bit.
"""
import json
import math
import os
import pathlib
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import grangas
from conftest import TINY, cli, same_results, strip_wall_clock


def summary(path):
    return strip_wall_clock(json.loads((path / "summary.json").read_text()))


def test_run_matches_cli(exe, tiny, tmp_path):
    calls = []
    r = grangas.run(tiny, out=tmp_path / "py", progress=lambda d, t, s: calls.append((d, t, s)))
    cli(exe, "run", tmp_path / "py" / "config.toml", "--out", tmp_path / "cli", "-q")
    assert summary(tmp_path / "py") == summary(tmp_path / "cli")
    assert same_results(tmp_path / "py" / "results.h5", tmp_path / "cli" / "results.h5") > 20
    assert (tmp_path / "py" / "config.toml").read_text() == tiny.to_toml()
    # progress: every stage and data set, increasing, ending at the whole
    assert len(calls) >= 3 and calls[-1][0] == pytest.approx(calls[-1][1])
    assert all(a[0] <= b[0] for a, b in zip(calls, calls[1:]))
    assert isinstance(r, grangas.Run) and r.exit_code == 0
    assert r.summary["n_particles"] == 256 and r.config == tiny


def test_summaries_name_the_build(exe, tiny, tmp_path):
    """summary.json of `run` and `dsmc`, and `grangas --version`, name the commit of the source."""
    r = grangas.run(tiny, out=tmp_path / "md", progress=False)
    cli(exe, "dsmc", tmp_path / "md" / "config.toml", "--out", tmp_path / "dsmc", "-q")
    dsmc = json.loads((tmp_path / "dsmc" / "summary.json").read_text())
    info = grangas.build_info
    assert r.summary["provenance"] == info and dsmc["provenance"] == info
    assert info["version"] == grangas.__version__
    assert info["commit"] in cli(exe, "--version").stdout
    src = pathlib.Path(__file__).resolve().parents[2]
    try:
        head = subprocess.run(["git", "-C", src, "rev-parse", "HEAD"], capture_output=True,
                              text=True)
    except FileNotFoundError:  # no git on this machine: the build could not ask either
        head = None
    if head is not None and head.returncode == 0:  # a checkout: the commit it was built from
        short = info["commit"].removesuffix("-dirty").rsplit("-g", 1)[-1]
        assert len(short) >= 7 and head.stdout.startswith(short)
    else:
        assert info["commit"] == "unknown"


def test_run_refuses_a_directory_with_a_run(exe, tiny, tmp_path):
    grangas.run(tiny, out=tmp_path / "a", progress=False)
    with pytest.raises(grangas.InputError) as err:
        grangas.run(tiny, out=tmp_path / "a", progress=False)
    p = cli(exe, "run", "--out", tmp_path / "a", check=False)
    assert p.returncode == 2 and p.stderr == f"grangas: error: {err.value}\n"


def test_tqdm_bar_and_keyword_tables(tmp_path, capsys):
    r = grangas.run(TINY, out=tmp_path / "k", progress=True, system={"restitution": 0.9})
    assert r.config["system.restitution"] == 0.9
    assert "100" in capsys.readouterr().err  # the bar reached 100 %


CHILD = textwrap.dedent("""
    import sys, grangas
    cfg = grangas.Config(grangas.Config({tiny!r}), run={{"data_sets": 40}})
    def progress(done, total, status):
        print("progress", done, flush=True)
    try:
        grangas.run(cfg, out={out!r}, progress=progress)
    except KeyboardInterrupt as e:
        print("interrupted:", e, flush=True)
        sys.exit(5)
    sys.exit(0)
""")


def test_ctrl_c_checkpoints_and_resume_finishes_bit_for_bit(exe, tmp_path):
    out = tmp_path / "int"
    child = subprocess.Popen([sys.executable, "-c", CHILD.format(tiny=TINY, out=str(out))],
                             stdout=subprocess.PIPE, text=True, env=os.environ.copy())
    seen = 0
    for line in child.stdout:
        if line.startswith("progress"):
            seen += 1
            if seen == 3:  # in the middle of the data sets
                child.send_signal(signal.SIGINT)
        if line.startswith("interrupted"):
            assert "grangas.resume" in line
    assert child.wait(timeout=120) == 5
    assert (out / "checkpoint.bin").is_file() and not (out / "summary.json").exists()
    r = grangas.resume(out, progress=False)
    cli(exe, "run", out / "config.toml", "--out", tmp_path / "whole", "-q")
    assert summary(out) == summary(tmp_path / "whole")
    assert r.summary["data_sets"] == 40


def test_run_reads_summary_entries_and_datasets(exe, tiny, tmp_path):
    # The accessors the figures read a run with (one reader, grangas_plots.loader builds on it).
    r = grangas.run(tiny, out=tmp_path / "a", progress=False)
    s = r.summary
    assert r.value("sonine.a2.mean") == s["sonine"]["a2"]["mean"]
    assert r.value("no.such.key", 7) == 7 and math.isnan(r.number("no.such.key"))
    assert (r.method, r.restitution, r.n_particles, r.data_sets) == ("md", 0.6, 256, 3)
    assert r.volume_fraction == s["volume_fraction"] and r.box_length == s["box_length"]
    f = r.curve("distribution/f")
    assert np.array_equal(r.array("distribution/f/mean"), f.mean)
    assert r.array("distribution/f/per_set").dtype == np.float64
    assert r.has("distribution/c") and not r.has("no/such")
    with pytest.raises(KeyError):
        r.array("no/such")
    # A DSMC run of the same config reads the same way, as method "dsmc".
    cli(exe, "dsmc", tmp_path / "a" / "config.toml", "--out", tmp_path / "d", "-q")
    d = grangas.load(tmp_path / "d")
    assert d.method == "dsmc" and d.restitution == 0.6 and d.has("sonine/orthogonality/mean")
    # summary.json rewritten: the Run reads the new one.
    (tmp_path / "a" / "summary.json").write_text('{"status": "ok", "restitution": 0.25}')
    assert r.restitution == 0.25 and r.method == "md"


def test_load_curves_xarray_dataframe(tiny, tmp_path):
    grangas.run(tiny, out=tmp_path / "l", progress=False)
    r = grangas.load(tmp_path / "l")
    f = r.curve("distribution/f")
    assert f.axis_name == "c" and f.per_set.shape == (3, len(f.axis)) and len(f.mean) == len(f.axis)
    assert np.allclose(f.mean, f.per_set.mean(axis=0))
    # Eq. 22: int f dc = 1 up to the mass beyond c_max (none at N = 256 in 6 thermal speeds)
    assert np.sum(f.mean) * (f.axis[1] - f.axis[0]) == pytest.approx(1.0, abs=1e-12)
    assert r.curve("orthogonality").name == "sonine/orthogonality"
    with pytest.raises(KeyError):
        r.curve("no_such_curve")
    ds = r.to_xarray()
    assert ds.distribution_f.dims == ("data_set", "c")
    assert np.array_equal(ds["c"].values, f.axis)
    assert np.array_equal(ds.distribution_f.values, f.per_set)
    df = r.to_dataframe()
    assert len(df) == 3 and "temperature" in df and "time" in df
    # data_sets/temperature is Eq. 6 at the data-set instants: the summary's temperature.snapshot
    # (temperature.mean is the time average over the intervals, docs/measurements.md).
    assert df["temperature"].mean() == pytest.approx(
        r.summary["temperature"]["snapshot"]["mean"], rel=1e-12)


COOLING = {"system": {"n_particles": 500, "volume_fraction": 0.02, "restitution": 0.6},
           "forcing": {"kind": "none"},
           "run": {"protocol": "cooling", "equilibration": 10, "cooling_collisions": 10,
                   "cooling_samples": 8, "replicas": 2}}


def test_cooling_progress_reaches_the_callback(exe, tmp_path):
    """A cooling run reports progress like a steady one (the one run driver): increasing, ending
    at the whole (one unit per replica), and writes what `grangas run` writes."""
    calls = []
    r = grangas.run(COOLING, out=tmp_path / "py", threads=2,
                    progress=lambda d, t, s: calls.append((d, t, s)))
    assert r.exit_code == 0 and r.summary["protocol"] == "cooling" and r.summary["status"] == "ok"
    # every sample of both replicas at least
    assert len(calls) >= 2 * 8 and all(t == 2 for _, t, _ in calls)
    assert all(a[0] <= b[0] for a, b in zip(calls, calls[1:]))
    assert calls[-1][0] == pytest.approx(2)
    cli(exe, "run", tmp_path / "py" / "config.toml", "--out", tmp_path / "cli", "-q")
    cooling = [json.loads((tmp_path / d / "cooling.json").read_text()) for d in ("py", "cli")]
    assert cooling[0] == cooling[1]
