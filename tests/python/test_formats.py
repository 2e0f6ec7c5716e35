"""The run's files open with the ecosystem's readers and their defaults (docs/formats.md):
ASE (extended XYZ velocities), MDAnalysis (H5MD via Run.universe, LAMMPS dump by extension),
h5py (H5MD author), xarray (results.h5), gsd (Run.to_gsd)."""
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
    assert head == "ITEM: ATOMS id type x y z vx vy vz radius"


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
    c = ds["distribution/f"].coords["distribution/c"].values
    assert np.array_equal(c, run.curve("distribution/f").axis)
    assert ds["sonine/orthogonality"].dims == ("sonine/k",)
    assert ds["distribution/f"].attrs.get("equation")
