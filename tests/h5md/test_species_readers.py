#!/usr/bin/python3
"""A mixture's species as third-party readers see them with their defaults (docs/formats.md):
h5py reads trajectory.h5's H5MD 1.1 species (an enumeration whose names are the species'),
mass and diameter; ASE reads trajectory.xyz's species column as symbols with masses and the
velocities; MDAnalysis reads trajectory.lammpsdump's types; grangas.trajectory.write_gsd gives
GSD's particles/types, typeid, diameter and mass (read back with the gsd package), and
grangas.trajectory.universe gives MDAnalysis the masses, radii and types. The frames are the
C++ fixture's (h5md_fixture OUTDIR --species), compared with its expected.json.

Usage: test_species_readers.py PATH/TO/h5md_fixture
"""
import json
import os
import subprocess
import sys
import tempfile
import warnings

import h5py
import numpy as np

warnings.filterwarnings("ignore")  # MDAnalysis' deprecation and mass-guessing chatter

NAMES = ["Ar", "Xe"]
DIAMETER = np.array([1.0, 2.0])
MASS = np.array([1.0, 8.0])


def check(cond, what):
    if not cond:
        raise AssertionError(what)


def main():
    fixture = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="grangas_species_") as d:
        subprocess.run([fixture, d, "--species"], check=True)
        with open(os.path.join(d, "expected.json")) as f:
            want = json.load(f)
        n = want["n"]
        frames = want["frames"]
        sp = np.array(frames[0]["species"])  # by id (rows are in id order)
        check(set(sp.tolist()) == {0, 1}, "the fixture holds both species")

        # h5py: the H5MD 1.1 elements, one value per particle in id order.
        h5 = os.path.join(d, "trajectory.h5")
        with h5py.File(h5, "r") as f:
            part = f["particles/all"]
            members = h5py.check_enum_dtype(part["species"].dtype)
            check(members == {"Ar": 0, "Xe": 1}, f"species enumeration {members}")
            check(np.array_equal(part["species"][()], sp), "species values")
            check(np.array_equal(part["mass"][()], MASS[sp]), "mass")
            check(np.array_equal(part["diameter"][()], DIAMETER[sp]), "diameter")
            check(part["species"].shape == (n,), "species is time-independent [N]")

        # ASE: the species column as chemical symbols, masses, velocities = momenta / masses.
        import ase.io
        atoms = ase.io.read(os.path.join(d, "trajectory.xyz"), index=":")
        check(len(atoms) == len(frames), "ASE frame count")
        for a, fr in zip(atoms, frames):
            check(a.get_chemical_symbols() == [NAMES[s] for s in sp], "ASE symbols")
            check(np.array_equal(a.get_masses(), MASS[sp]), "ASE masses")
            check(np.array_equal(a.get_positions(), np.array(fr["pos"])), "ASE positions")
            # m = 1 and 8 are powers of two: m v / m is v exactly
            check(np.array_equal(a.get_velocities(), np.array(fr["vel"])), "ASE velocities")
            check(np.array_equal(a.arrays["radius"], 0.5 * DIAMETER[sp]), "ASE radius array")

        # MDAnalysis' LAMMPS dump reader: type = species + 1 (sorted by id).
        import MDAnalysis as mda
        lu = mda.Universe(os.path.join(d, "trajectory.lammpsdump"))
        check(len(lu.atoms) == n, "LAMMPS atoms")
        check(np.array_equal(lu.atoms.types.astype(int), sp + 1), "LAMMPS types")
        for ts, fr in zip(lu.trajectory, frames):
            check(np.allclose(ts.positions, np.array(fr["pos"]), atol=1e-5), "LAMMPS positions")
        lu.trajectory.close()

        # GSD in HOOMD's schema from grangas.trajectory.write_gsd, read with the gsd package.
        from grangas import trajectory
        import gsd.hoomd
        g = os.path.join(d, "trajectory.gsd")
        trajectory.write_gsd(h5, g)
        mode = "r" if hasattr(gsd.hoomd, "Frame") else "rb"
        with gsd.hoomd.open(g, mode) as t:
            check(len(t) == len(frames), "GSD frame count")
            for fr, want_fr in zip(t, frames):
                p = fr.particles
                check(list(p.types) == NAMES, f"GSD types {p.types}")
                check(np.array_equal(p.typeid, sp), "GSD typeid")
                check(np.array_equal(p.diameter, DIAMETER[sp].astype(np.float32)), "GSD diameter")
                check(np.array_equal(p.mass, MASS[sp].astype(np.float32)), "GSD mass")
                L = fr.configuration.box[0]
                check(np.allclose(p.position + L / 2, np.array(want_fr["pos"]), atol=1e-5),
                      "GSD positions")

        u = trajectory.universe(h5)
        check(np.array_equal(u.atoms.masses, MASS[sp]), "universe masses")
        check(np.array_equal(u.atoms.radii, 0.5 * DIAMETER[sp]), "universe radii")
        check(list(u.atoms.types) == [NAMES[s] for s in sp], "universe types")
        u.trajectory.close()
    print("ok")


if __name__ == "__main__":
    main()
