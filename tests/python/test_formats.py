"""The run's files open with the ecosystem's readers and their defaults (docs/formats.md):
ASE (extended XYZ velocities), MDAnalysis (H5MD via Run.universe, LAMMPS dump by extension; the
dump's time and radius columns), h5py (H5MD author), xarray (results.h5), gsd (Run.to_gsd)."""
import os
import pwd
import warnings

import h5py
import numpy as np
import pytest

import grangas
from conftest import TINY

warnings.filterwarnings("ignore", category=DeprecationWarning)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    cfg = grangas.Config(TINY, output={"snapshots": True, "snapshot_format": "all"})
    return grangas.run(cfg, out=tmp_path_factory.mktemp("fmt") / "r", progress=False)


def test_ase_reads_velocities(run):
    import ase.io
    frames = ase.io.read(run.path / "trajectory.xyz", index=":")
    want = run.trajectory()
    assert len(frames) == len(want) == 3
    for atoms, fr in zip(frames, want):
        assert np.array_equal(atoms.get_positions(), fr.positions)
        assert np.array_equal(atoms.get_velocities(), fr.velocities)  # m = 1: exact
        assert np.allclose(atoms.cell.lengths(), fr.box_length) and all(atoms.pbc)
        assert atoms.info["Time"] == fr.time


def test_mdanalysis_defaults(run):
    import MDAnalysis as mda
    want = run.trajectory()
    u = run.universe()
    assert len(u.atoms) == 256 and u.trajectory.n_frames == 3
    for ts, fr in zip(u.trajectory, want):
        assert np.allclose(ts.positions, fr.positions, atol=1e-4)  # float32 in MDAnalysis
        assert np.allclose(ts.velocities, fr.velocities, atol=1e-5)
        assert ts.time == pytest.approx(fr.time, rel=1e-12)
    assert np.all(u.atoms.radii == 0.5)
    lu = mda.Universe(str(run.path / "trajectory.lammpsdump"))  # extension picks the reader
    assert lu.trajectory.n_frames == 3
    for ts, fr in zip(lu.trajectory, want):
        assert np.allclose(ts.positions, fr.positions, atol=1e-4)
        assert np.allclose(ts.velocities, fr.velocities, atol=1e-5)
    head = (run.path / "trajectory.lammpsdump").read_text().splitlines()[8]
    assert head == "ITEM: ATOMS id type x y z vx vy vz radius v_time"


def lammps_frames(path):
    """The dump read as LAMMPS' read_dump and OVITO do: ITEM blocks by name, columns by label."""
    lines, frames = path.read_text().splitlines(), []
    i = 0
    while i < len(lines):
        assert lines[i] == "ITEM: TIMESTEP", lines[i]
        n = int(lines[i + 3])
        cols = lines[i + 8].split()[2:]
        rows = np.array([[float(x) for x in r.split()] for r in lines[i + 9:i + 9 + n]])
        frames.append((int(lines[i + 1]), {c: rows[:, k] for k, c in enumerate(cols)}))
        i += 9 + n
    return frames


def test_lammps_dump_carries_time_and_radius(run):
    want = run.trajectory()
    frames = lammps_frames(run.path / "trajectory.lammpsdump")
    assert [step for step, _ in frames] == [0, 1, 2]
    for (_, cols), fr in zip(frames, want):
        assert np.all(cols["v_time"] == fr.time)  # exact: shortest round-trip text
        assert np.all(cols["radius"] == 0.5)
        assert np.array_equal(cols["id"] - 1, np.arange(256))
        assert np.array_equal(np.column_stack([cols["vx"], cols["vy"], cols["vz"]]),
                              fr.velocities)
    assert len({fr.time for fr in want}) == 3  # three different times, so the test can fail


def test_lammps_time_block_breaks_mdanalysis_24(run, tmp_path):
    """The evidence behind the v_time column (docs/formats.md): LAMMPS' `dump_modify time yes`
    layout, ITEM: TIME / t before each ITEM: TIMESTEP, fails in MDAnalysis 2.4's DumpReader."""
    import MDAnalysis as mda
    if not mda.__version__.startswith("2.4"):
        pytest.skip(f"MDAnalysis {mda.__version__}: the check is about Debian 12's 2.4")
    text = (run.path / "trajectory.lammpsdump").read_text()
    with_block = text.replace("ITEM: TIMESTEP\n", "ITEM: TIME\n1.5\nITEM: TIMESTEP\n")
    (tmp_path / "t.lammpsdump").write_text(with_block)
    with pytest.raises(ValueError):
        u = mda.Universe(str(tmp_path / "t.lammpsdump"))
        for _ in u.trajectory:
            pass


def test_h5md_author_is_the_user(run):
    pw = pwd.getpwuid(os.getuid())
    real = pw.pw_gecos.split(",")[0] or pw.pw_name
    with h5py.File(run.path / "trajectory.h5") as f:
        author = f["h5md/author"].attrs["name"]
        author = author.decode() if isinstance(author, bytes) else str(author)
        creator = f["h5md/creator"].attrs["name"]
    assert author == real
    assert (creator.decode() if isinstance(creator, bytes) else str(creator)) == "grangas"


def test_gsd_round_trip(run, tmp_path):
    import gsd.hoomd
    path = run.to_gsd(tmp_path / "t.gsd")
    want = run.trajectory()
    with gsd.hoomd.open(str(path)) as t:
        assert len(t) == 3
        for fr, w in zip(t, want):
            L = w.box_length
            assert np.allclose(fr.configuration.box[:3], L)
            assert np.allclose(fr.particles.position + L / 2, w.positions, atol=1e-4)
            assert np.all(np.abs(fr.particles.position) <= L / 2)
            assert np.allclose(fr.particles.velocity, w.velocities, atol=1e-5)
            assert np.all(fr.particles.diameter == 1)
            assert fr.log["grangas/time"][0] == w.time


def test_xarray_coordinates(run):
    ds = run.to_xarray()
    c = ds["distribution_f"].coords["c"].values
    assert np.array_equal(c, run.curve("distribution/f").axis)
    assert ds["sonine_orthogonality_mean"].dims == ("k",)
    assert ds["distribution_f"].attrs.get("equation")
