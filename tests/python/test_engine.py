"""grangas.Engine from numpy arrays: momentum conservation, energy bookkeeping, and the CLI's
trajectory bit for bit (same initial state, same EngineParams, same advance_to times)."""
import re

import h5py
import numpy as np
import pytest

import grangas
from conftest import TINY


def test_engine_from_numpy_conserves_momentum():
    rng = np.random.default_rng(3)
    n, L = 300, 12.0
    pos = grangas.initial_state({"system": {"n_particles": n, "box_length": L}})[0]
    vel = rng.normal(size=(n, 3))
    vel -= vel.mean(axis=0)
    e = grangas.Engine(pos, vel, box_length=L, restitution=0.7, noise_strength=0.5, seed=4)
    p0 = e.momentum()
    e.advance_to(5.0)
    st = e.stats
    assert e.time == 5.0 and st["collisions"] > 1000 and st["kicks"] > 1000
    # Collisions and paired kicks change momentum by +-J exactly in pairs, so the total moves
    # only by rounding: ~1e-16 per change times sqrt(1e4 changes) in |v| ~ 1 units: << 1e-9.
    assert np.max(np.abs(e.momentum() - p0)) < 1e-9
    # Energy: K(t) - K(0) = injected - dissipated (both counted by the engine).
    k0 = 0.5 * np.sum(vel ** 2)
    assert e.kinetic_energy() - k0 == pytest.approx(
        st["injected_energy"] - st["dissipated_energy"], abs=1e-8 * k0)
    snap = e.snapshot()
    assert snap.positions.shape == (n, 3) and np.array_equal(snap.ids, np.arange(n))
    assert np.all((snap.positions >= 0) & (snap.positions < L))
    assert e.min_pair_distance() > 1 - 1e-9


def test_elastic_engine_keeps_energy():
    n, L = 200, 10.0
    pos = grangas.initial_state({"system": {"n_particles": n, "box_length": L}})[0]
    vel = np.random.default_rng(1).normal(size=(n, 3))
    e = grangas.Engine(pos, vel, box_length=L, restitution=1.0)
    k0 = e.kinetic_energy()
    e.advance_to(10.0)
    assert e.stats["collisions"] > 1000 and e.stats["kicks"] == 0
    assert e.kinetic_energy() == pytest.approx(k0, rel=1e-12)


def test_bad_arrays():
    with pytest.raises(ValueError):
        grangas.Engine(np.zeros((4, 2)), np.zeros((4, 2)), box_length=10.0)
    with pytest.raises(grangas.InputError):
        grangas.Engine(np.zeros((4, 3)), np.zeros((5, 3)), box_length=10.0)


def test_engine_replays_the_cli_trajectory(exe, tmp_path):
    cfg = grangas.Config(TINY, forcing={"refine": False}, output={"snapshots": True})
    run = grangas.run(cfg, out=tmp_path / "r", progress=False)
    stages = len(re.findall(r"equilibration stage", (tmp_path / "r" / "run.log").read_text()))
    assert stages >= 5
    eng = grangas.Engine.from_config(cfg)
    plan = cfg.plan()
    half = 0.5 * plan["equilibration_time"] / 5  # run/equilibrate.cpp: two halves per stage
    for _ in range(2 * stages):
        eng.advance_to(eng.time + half)
    t_start = eng.time
    frames = run.trajectory()
    assert len(frames) == 3
    for k, fr in enumerate(frames):
        # Data set k is taken off the kick phase, at t_start + (k+1) dt + u_k dt_kick
        # (docs/measurements.md): the frame's own time says where.
        assert t_start + (k + 1) * plan["data_set_interval"] <= fr.time
        eng.advance_to(fr.time)
        s = eng.snapshot()
        assert s.time == fr.time
        assert np.array_equal(s.positions, fr.positions), f"positions of data set {k}"
        assert np.array_equal(s.velocities, fr.velocities), f"velocities of data set {k}"
    with h5py.File(tmp_path / "r" / "trajectory.h5") as f:
        assert f["particles/all/position/value"].shape == (3, 256, 3)


@pytest.mark.parametrize("t", [float("nan"), float("inf"), -1.0, 1e300])
def test_advance_to_refuses_a_time_that_never_comes(t):
    # NaN, inf and 1e300 hung for ever (ignoring Ctrl-C); a time in the past is refused too.
    # 1e300 is beyond the 2^52 1e-4 / N mean collision times the clock resolves.
    e = grangas.Engine.from_config(TINY)
    with pytest.raises(grangas.InputError, match=r"advance_to\(t = .*allowed range \["):
        e.advance_to(t)
    assert e.time == 0.0
    e.advance_to(1.0)
    assert e.time == 1.0
    with pytest.raises(grangas.InputError):
        e._e.advance_to(float("nan"))  # the binding itself, without the plan's clock limit
