"""grangas.Simulation: the CLI's numbers bit for bit (GSD and H5MD writers, Logger, Sampler),
run() twice against once, save/load, pickle and deepcopy of an Engine, set_snapshot's checks.
Each Simulation is the tiny run of conftest (N = 256, 3 data sets of 5 tau): well under a second."""
import copy
import json
import pickle

import h5py
import numpy as np
import pytest

import grangas
from conftest import TINY as TINY_ALL_CORES, cli

# One engine thread: the results are the same for any number (the engine's promise), and a
# loaded 2-core machine wakes no pool for tiny batches.
TINY = grangas.Config(TINY_ALL_CORES, engine={"threads": 1})


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    """`grangas run` of TINY with its trajectory (refinement of F on, as by default)."""
    import os
    d = tmp_path_factory.mktemp("cli")
    cfg = TINY.replace(output={"snapshots": True})
    cfg.save(d / "run.toml")
    cli(os.environ["GRANGAS_EXE"], "run", d / "run.toml", "--out", d / "r", "-q")
    return cfg, grangas.load(d / "r")


def measured(cfg, tmp_path):
    """A Simulation of cfg with every operation, equilibrated and run over its data sets."""
    sim = grangas.Simulation(cfg)
    ops = {"gsd": grangas.GSD(tmp_path / "t.gsd"), "h5md": grangas.H5MD(tmp_path / "t.h5"),
           "log": grangas.Logger(grangas.DataSets()), "sampler": grangas.Sampler()}
    sim.operations += list(ops.values())
    sim.equilibrate()
    sim.run(data_sets=cfg["run.data_sets"])
    return sim, ops


def test_simulation_gives_the_cli_numbers(cli_run, tmp_path):
    cfg, run = cli_run
    sim, ops = measured(cfg, tmp_path)
    frames = run.trajectory()
    assert len(frames) == 3 and ops["gsd"].frames == 3 and len(ops["log"]) == 3
    import gsd.hoomd
    with gsd.hoomd.open(str(tmp_path / "t.gsd"), "rb") as g:
        assert len(g) == 3
        for k, (fr, gf) in enumerate(zip(frames, g)):
            assert gf.log["grangas/time"][0] == fr.time, k
            # GSD holds float32 positions about the box centre (trajectory.py's conversion).
            want = (fr.positions - 0.5 * fr.box_length).astype(np.float32)
            assert np.array_equal(gf.particles.position, want), f"GSD positions of set {k}"
            assert np.array_equal(gf.particles.velocity, fr.velocities.astype(np.float32))
    ours = grangas.trajectory.read_frames(tmp_path / "t.h5")
    for k, (fr, s) in enumerate(zip(frames, ours)):
        assert s.time == fr.time
        assert np.array_equal(s.positions, fr.positions), f"H5MD positions of set {k}"
        assert np.array_equal(s.velocities, fr.velocities), f"H5MD velocities of set {k}"
    # The logger's rows are results.h5's per-set thermodynamics, exactly.
    log = ops["log"].to_dataframe()
    # results.h5's thermo/temperature is the interval's time average; data_sets/ the instant.
    pairs = {"mean_temperature": "thermo/temperature", "temperature": "data_sets/temperature",
             "time": "data_sets/time"}
    for name in ("collision_frequency", "collision_frequency_fast", "pressure", "injected_rate",
                 "dissipated_rate", "momentum", "guarded_fraction"):
        pairs[name] = f"thermo/{name}"
    for name, dataset in pairs.items():
        want = np.ravel(run.array(f"{dataset}/per_set"))
        assert np.array_equal(log[name].to_numpy(), want), name
    # The sampler's summary is the measurement part of the run's summary.json.
    ours = ops["sampler"].summary()
    for key in ("sonine", "sonine_recursion", "tail", "correlation"):
        assert json.dumps(ours[key], sort_keys=True) == json.dumps(run.summary[key],
                                                                   sort_keys=True), key
    # (summary.json's temperature is the run's: its mean is the thermo time average.)
    assert ours["temperature"]["mean"] == run.summary["temperature"]["snapshot"]["mean"]
    # F was refined by the equilibration (stages of the CLI's log).
    assert sim.equilibration["stages"] >= 5 and sim.noise_strength != cfg.plan()["strength"]


def test_run_twice_equals_one_run_of_the_sum():
    def sim_with_log():
        sim = grangas.Simulation(TINY)
        log = grangas.Logger(1.0)  # the engine stops at every tau, so a split there is free
        sim.operations.append(log)
        return sim, log

    a, la = sim_with_log()
    a.run(time=2.0).run(time=3.0)
    b, lb = sim_with_log()
    b.run(time=5.0)
    assert a.time == b.time and len(la) == len(lb) == 5
    sa, sb = a.state.get_snapshot(), b.state.get_snapshot()
    assert np.array_equal(sa.positions, sb.positions) and np.array_equal(sa.velocities,
                                                                          sb.velocities)
    assert la.rows == lb.rows
    # A split where the engine would not stop adds a synchronisation: the numbers differ (so
    # the comparison above could fail), which the Simulation's docstring states. (2.537 tau is
    # neither a logger time nor a kick time: kicks come every 0.1 tau at N_k = N.)
    c, lc = sim_with_log()
    c.run(time=2.537).run(time=5.0 - 2.537)
    assert not np.array_equal(c.state.get_snapshot().positions, sb.positions)


def test_collisions_and_data_sets():
    sim = grangas.Simulation(TINY)
    c0 = sim.state.stats["collisions"]
    sim.run(collisions=1000)
    done = sim.state.stats["collisions"] - c0
    # Steps sized by the measured rate: at least 1000, and the last step overshoots by about
    # its own fluctuation (sqrt of its ~tens of collisions), far below 1000.
    assert 1000 <= done < 1300
    k = sim.data_sets  # data-set times passed on the way (t_start = 0: never equilibrated)
    sim.run(data_sets=2)
    assert sim.data_sets == k + 2 and sim.time == sim.data_set_time(k + 1)
    with pytest.raises(grangas.InputError, match="exactly one"):
        sim.run(time=1.0, collisions=5)
    with pytest.raises(grangas.InputError, match="time"):
        sim.run(time=float("nan"))


def test_save_and_load_resume_bit_for_bit(tmp_path):
    sim = grangas.Simulation(TINY)
    sim.equilibrate()
    sim.run(data_sets=1)
    sim.run(time=1.3)  # between data sets
    t_saved = sim.time
    sim.save(tmp_path / "sim.ckpt")
    log = grangas.Logger(grangas.DataSets())
    sim.operations.append(log)
    sim.run(data_sets=2)
    back = grangas.Simulation.load(tmp_path / "sim.ckpt")
    assert back.time == t_saved
    assert back.data_sets == 1 and back.t_start == sim.t_start
    assert back.noise_strength == sim.noise_strength
    log2 = grangas.Logger(grangas.DataSets())
    back.operations.append(log2)
    back.run(data_sets=2)
    assert back.time == sim.time and log2.rows == log.rows
    s, t = sim.state.get_snapshot(), back.state.get_snapshot()
    assert np.array_equal(s.positions, t.positions) and np.array_equal(s.velocities, t.velocities)
    assert sim.state.stats == back.state.stats
    # A damaged checkpoint is refused by the checkpoint's checksum, naming the file.
    raw = bytearray((tmp_path / "sim.ckpt").read_bytes())
    raw[len(raw) // 2] ^= 0x10
    (tmp_path / "bad.ckpt").write_bytes(bytes(raw))
    with pytest.raises(grangas.InputError, match="bad.ckpt"):
        grangas.Simulation.load(tmp_path / "bad.ckpt")
    with pytest.raises(grangas.InputError, match="cannot be read"):
        grangas.Simulation.load(tmp_path / "missing.ckpt")


def test_engine_pickle_and_deepcopy_continue_bit_for_bit():
    e = grangas.Engine.from_config(TINY)
    e.advance_to(1.0)
    p = pickle.loads(pickle.dumps(e))
    d = copy.deepcopy(e)
    assert p.time == d.time == e.time and p.stats == e.stats
    for x in (e, p, d):
        x.advance_to(2.5)
    s = e.snapshot()
    for x in (p, d):
        assert np.array_equal(x.snapshot().positions, s.positions)
        assert np.array_equal(x.snapshot().velocities, s.velocities)
        assert x.stats == e.stats and x.noise_strength == e.noise_strength
    with pytest.raises(grangas.InputError, match="saved state"):
        grangas.Engine.from_state(e.config, b"not an engine state")


def test_set_snapshot_checks_the_state():
    sim = grangas.Simulation(TINY)
    sim.run(time=2.0)  # the lattice start has no collision for the first tau or so
    snap = sim.state.get_snapshot()
    before = (sim.time, snap.positions.copy())
    bad = snap.positions.copy()
    bad[7] = bad[3] + [0.3, 0.0, 0.0]  # particles 3 and 7 overlap
    with pytest.raises(grangas.InputError, match="overlap"):
        sim.state.set_snapshot((bad, snap.velocities))
    v = snap.velocities.copy()
    v[5, 1] = np.nan
    with pytest.raises(grangas.InputError, match="5"):
        sim.state.set_snapshot((snap.positions, v))
    with pytest.raises(grangas.InputError, match="N = 256"):
        sim.state.set_snapshot((snap.positions[:10], snap.velocities[:10]))
    with pytest.raises(grangas.InputError, match="box_length"):
        sim.state.set_snapshot(snap._replace(box_length=snap.box_length * 2))
    # Refused states leave the Simulation as it was.
    assert sim.time == before[0]
    assert np.array_equal(sim.state.get_snapshot().positions, before[1])
    # A good state: the velocities reversed, the clock and counters going on.
    c = sim.state.stats["collisions"]
    sim.state.set_snapshot(snap._replace(velocities=-snap.velocities))
    assert np.array_equal(sim.state.get_snapshot().velocities, -snap.velocities)
    sim.run(time=0.5)
    assert sim.state.stats["collisions"] > c


def test_writers_continue_over_runs(tmp_path):
    sim = grangas.Simulation(TINY)
    xyz, dump = grangas.XYZ(tmp_path / "t.xyz", 1.0), grangas.LAMMPS(tmp_path / "t.dump", 1.0)
    h5, gsd_ = grangas.H5MD(tmp_path / "t.h5", 1.0), grangas.GSD(tmp_path / "t.gsd", 1.0)
    sim.operations += [xyz, dump, h5, gsd_]
    sim.run(time=2.0)
    assert (tmp_path / "t.xyz").exists() and not (tmp_path / "t.xyz.part").exists()
    sim.run(time=1.0)
    n = sim.n_particles
    assert len((tmp_path / "t.xyz").read_text().splitlines()) == 3 * (n + 2)
    assert len((tmp_path / "t.dump").read_text().splitlines()) == 3 * (n + 9)
    with h5py.File(tmp_path / "t.h5") as f:
        assert f["particles/all/position/value"].shape == (3, n, 3)
        assert list(f["particles/all/position/step"][()]) == [0, 1, 2]
    import gsd.hoomd
    with gsd.hoomd.open(str(tmp_path / "t.gsd"), "rb") as g:
        assert [fr.configuration.step for fr in g] == [0, 1, 2]
        assert g[2].log["grangas/time"][0] == sim.time


def test_the_docs_snippet_runs(tmp_path, monkeypatch):
    # docs/python.md's Simulation example as written (with conftest's tiny system on top).
    from test_readme import blocks, run_snippet
    monkeypatch.chdir(tmp_path)
    shown = dict(run_snippet(blocks("docs/python.md", "## Simulations step by step")[0]))
    df = shown["log.to_dataframe()"]
    assert len(df) >= 3 and {"temperature", "pressure", "collision_frequency"} <= set(df.columns)
    assert "mean" in shown['smp.summary()["sonine"]["a2"]']
    assert (tmp_path / "traj.gsd").exists() and (tmp_path / "sim.ckpt").exists()
