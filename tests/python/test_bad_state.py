"""Bad input from Python is grangas.InputError, never a run on nonsense or a raw OSError.

grangas.Engine checks every state as system.initial is (overlaps, also across the periodic
boundary, in O(N); finite positions and velocities; a box consistent with the positions) and
names the particle and the value; noise_strength and start_time must be finite and >= 0;
grangas.run(threads=) takes what the CLI's --threads takes; grangas.load and the readers of
results.h5 name a damaged file.
"""
import shutil

import numpy as np
import pytest

import grangas
from conftest import TINY

N, L = 64, 8.0


def lattice():
    return grangas.initial_state({"system": {"n_particles": N, "box_length": L}})[0]


def maxwell(seed=1):
    v = np.random.default_rng(seed).normal(size=(N, 3))
    return v - v.mean(axis=0)


def refused(match, *args, **kwargs):
    with pytest.raises(grangas.InputError, match=match) as e:
        grangas.Engine(*args, **kwargs)
    assert "\n" not in str(e.value)
    return str(e.value)


def test_the_lattice_is_accepted_and_runs():
    e = grangas.Engine(lattice(), maxwell(), box_length=L, restitution=0.8)
    e.advance_to(1.0)
    assert e.min_pair_distance() > 1 - 1e-9


def test_overlapping_spheres_are_refused():
    # 1000 random spheres at nu = 0.1 overlap many times (they ran to T = 0.615 before).
    rng = np.random.default_rng(5)
    n, box = 1000, (1000 * np.pi / 6 / 0.1) ** (1 / 3)
    pos = rng.uniform(0, box, size=(n, 3))
    msg = refused("overlap: distance", pos, rng.normal(size=(n, 3)), box_length=box)
    assert "particles" in msg
    # Two spheres 0.5 apart across the periodic boundary (x = 0.25 and x = L - 0.25), on a
    # grid of spacing 2 that is 1.6 or more from both.
    g = np.arange(1.0, L, 2.0)
    pos = np.array([[x, y, z] for x in g for y in g for z in g])
    pos[3], pos[7] = [0.25, 2, 2], [L - 0.25, 2, 2]
    refused(r"particles 3 and 7 overlap: distance 0\.5", pos, maxwell(), box_length=L)


@pytest.mark.parametrize("where", ["position", "velocity"])
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_numbers_are_refused(where, value):
    pos, vel = lattice(), maxwell()
    (pos if where == "position" else vel)[11, 1] = value
    msg = refused(f"particle 11 has {where}", pos, vel, box_length=L)
    assert ("nan" if np.isnan(value) else "inf") in msg


def test_positions_outside_the_box():
    pos = lattice()
    pos[5, 0] += L  # one box length off: wrapped when the box is given
    e = grangas.Engine(pos, maxwell(), box_length=L)
    assert np.allclose(e.snapshot().positions[5], lattice()[5])
    # Without box_length the box is N at nu = 0.214 (side 5.1 for N = 64), not the 8 that the
    # positions span: refused, naming the particle, its position and the box.
    msg = refused("outside the box", lattice(), maxwell())
    assert "box_length" in msg and "volume fraction 0.214" in msg


def test_start_time_and_noise_strength_must_be_finite_and_non_negative():
    for t in (np.nan, np.inf, -1.0):
        refused("start_time", lattice(), maxwell(), box_length=L, start_time=t)
    e = grangas.Engine(lattice(), maxwell(), box_length=L, noise_strength=0.5)
    for f in (np.nan, -5.0, np.inf):
        with pytest.raises(grangas.InputError, match="noise_strength"):
            e.noise_strength = f
        assert e.noise_strength == 0.5
    e.noise_strength = 0.25
    assert e.noise_strength == 0.25


def test_run_threads_as_the_cli(tmp_path):
    for threads in (-4, 257, 1.5, "2"):
        with pytest.raises(grangas.InputError, match="threads"):
            grangas.run(TINY, out=tmp_path / "r", threads=threads, progress=False)
        assert not (tmp_path / "r").exists()


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    return grangas.run(TINY, out=tmp_path_factory.mktemp("run") / "r", progress=False).path


def copy(finished, tmp_path):
    out = tmp_path / "copy"
    shutil.copytree(finished, out)
    return out


def test_load_names_a_damaged_summary_or_config(finished, tmp_path):
    d = copy(finished, tmp_path)
    (d / "summary.json").write_text('{"temperature": {"mean": 1.0')  # truncated
    with pytest.raises(grangas.InputError, match="summary.json"):
        grangas.load(d)
    (d / "summary.json").write_bytes(b"\xff\xfe\x00")
    with pytest.raises(grangas.InputError, match="summary.json"):
        grangas.load(d)
    shutil.copy(finished / "summary.json", d / "summary.json")
    (d / "config.toml").write_text("[system\nn_particles = ")
    with pytest.raises(grangas.InputError, match="config.toml"):
        grangas.load(d)


@pytest.mark.parametrize("damage", ["truncated", "zeros", "missing"])
def test_a_damaged_results_file_is_named(finished, tmp_path, damage):
    d = copy(finished, tmp_path)
    run = grangas.load(d)
    h5 = d / "results.h5"
    data = h5.read_bytes()
    if damage == "truncated":
        h5.write_bytes(data[: len(data) // 3])
    elif damage == "zeros":
        h5.write_bytes(data[:4096] + bytes(len(data) - 4096))
    else:
        h5.unlink()
    for read in (run.curves, lambda: run.curve("f"), run.to_xarray, run.scalars,
                 run.to_dataframe):
        with pytest.raises(grangas.InputError, match="results.h5") as e:
            read()
        assert "\n" not in str(e.value)


def test_a_byte_flipped_results_file_is_named(finished, tmp_path):
    """One byte flipped in the object header of distribution/f/mean (found through h5py, so the
    test follows the layout): h5py then fails with OSError, KeyError, ValueError,
    AttributeError or MemoryError depending on the byte. Each reader either reads the file or
    raises InputError naming it; never anything else (before, only OSError was named)."""
    import h5py
    d = copy(finished, tmp_path)
    run = grangas.load(d)
    h5 = d / "results.h5"
    data = h5.read_bytes()
    with h5py.File(h5, "r") as f:
        header = h5py.h5o.get_info(f["distribution/f/mean"].id).addr
    refused = 0
    for offset in range(header, header + 64, 4):  # 16 flips, ~3 s
        flipped = bytearray(data)
        flipped[offset] ^= 0xFF
        h5.write_bytes(bytes(flipped))
        for read in (run.curves, lambda: run.curve("distribution/f"), run.to_xarray,
                     run.scalars):  # to_dataframe reads through to_xarray
            try:
                read()
            except grangas.InputError as e:
                assert "results.h5" in str(e) and "\n" not in str(e), offset
                refused += 1
    assert refused > 0  # the header's bytes matter: some flips are refused
