#!/usr/bin/python3
"""Opens grangas's trajectory.h5 with MDAnalysis' H5MD reader (Debian's python3-mdanalysis) and
checks positions, velocities, box, time and step against the values the C++ fixture wrote; also
reads trajectory.lammpsdump with MDAnalysis' LAMMPS dump reader and trajectory.xyz with
h5py-free text parsing. Exits 77 (ctest SKIP_RETURN_CODE) when MDAnalysis is not installed.

Usage: test_mdanalysis.py PATH/TO/h5md_fixture
"""
import json
import os
import subprocess
import sys
import tempfile
import warnings

warnings.filterwarnings("ignore")  # MDAnalysis' deprecation and mass-guessing chatter

try:
    import numpy as np
    import MDAnalysis as mda
except ImportError as e:  # pragma: no cover
    print(f"skipped: {e} (install python3-mdanalysis)")
    sys.exit(77)


def check(cond, what):
    if not cond:
        raise AssertionError(what)


def main():
    fixture = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="grangas_mda_") as d:
        subprocess.run([fixture, d], check=True)
        with open(os.path.join(d, "expected.json")) as f:
            want = json.load(f)
        n, L = want["n"], want["box_length"]

        # H5MD carries no topology: MINIMAL with n_atoms (MDAnalysis' own n_atoms probe only
        # looks in /particles/trajectory). Reduced units: MDAnalysis must not convert them.
        u = mda.Universe(os.path.join(d, "trajectory.h5"), format="H5MD",
                         topology_format="MINIMAL", n_atoms=n, convert_units=False)
        check(len(u.atoms) == n, f"{len(u.atoms)} atoms, want {n}")
        check(u.trajectory.n_frames == len(want["frames"]), "frame count")
        for ts, fr in zip(u.trajectory, want["frames"]):
            # positions and velocities are float32 in MDAnalysis' Timestep: compare at that precision
            check(np.allclose(ts.positions, np.array(fr["pos"]), rtol=1e-6, atol=1e-6),
                  f"positions of frame {ts.frame}")
            check(np.allclose(ts.velocities, np.array(fr["vel"]), rtol=1e-6, atol=1e-6),
                  f"velocities of frame {ts.frame}")
            check(np.allclose(ts.dimensions, [L, L, L, 90, 90, 90]), f"box {ts.dimensions}")
            check(abs(ts.time - fr["time"]) < 1e-9, f"time {ts.time} vs {fr['time']}")
            check(int(ts.data["step"]) == fr["step"], f"step {ts.data['step']}")
        u.trajectory.close()

        # LAMMPS dump: ids are 1-based; MDAnalysis sorts atoms by id. The .lammpsdump extension
        # is MDAnalysis' own, so its defaults pick the reader and the topology parser.
        lu = mda.Universe(os.path.join(d, "trajectory.lammpsdump"))
        check(len(lu.atoms) == n, "LAMMPS atom count")
        check(lu.trajectory.n_frames == len(want["frames"]), "LAMMPS frame count")
        for ts, fr in zip(lu.trajectory, want["frames"]):
            check(np.allclose(ts.positions, np.array(fr["pos"]), rtol=1e-6, atol=1e-6),
                  f"LAMMPS positions of frame {ts.frame}")
            check(np.allclose(ts.velocities, np.array(fr["vel"]), rtol=1e-6, atol=1e-6),
                  f"LAMMPS velocities of frame {ts.frame}")
            check(np.allclose(ts.dimensions[:3], [L, L, L]), "LAMMPS box")

        # Extended XYZ: the same numbers to the last bit.
        with open(os.path.join(d, "trajectory.xyz")) as f:
            text = f.read().splitlines()
        for k, fr in enumerate(want["frames"]):
            block = text[k * (n + 2):(k + 1) * (n + 2)]
            check(int(block[0]) == n, "xyz count line")
            check(f'Lattice="{L:g} 0 0 0 {L:g} 0 0 0 {L:g}"' in block[1], block[1])
            rows = np.array([[float(x) for x in r.split()[1:]] for r in block[2:]])
            check(np.array_equal(rows[:, :3], np.array(fr["pos"])), "xyz positions")
            check(np.all(rows[:, 3] == 1.0), "xyz masses")
            check(np.array_equal(rows[:, 4:], np.array(fr["vel"])), "xyz momenta = velocities")
    print(f"MDAnalysis {mda.__version__}: H5MD, LAMMPS dump and extended XYZ checks passed")


if __name__ == "__main__":
    main()
