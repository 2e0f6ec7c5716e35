"""How much energy the box's longest waves carry: the momentum-density modes
j_k = sum_i v_i exp(-i k.r_i) of a run's final state (final.h5), split into the longitudinal
part (along k: sound) and the transverse part (shear), over the equipartition level N T per
component that an equilibrium fluid has at every k (docs/reproduction/README.md).

    python3 -m grangas_validation modes RUN_DIR... --out F.md

A heated granular gas carries far more than N T in its long shear waves (van Noije, Ernst,
Trizac & Pagonabarraga, PRE 59, 4326 (1999)); they relax slowly, over ~1 / (nu_s k^2), and
are what the long-range velocity correlations of Fig. 10 measure.
"""
import itertools
from pathlib import Path

import numpy as np

SHELLS = (1, 2, 3, 4)  # |n|^2 of k = 2 pi n / L: (1,0,0), (1,1,0), (1,1,1), (2,0,0) and kin


def shell_modes(n2):
    """One of each +-n pair with |n|^2 = n2 (j_-k is the conjugate of j_k)."""
    r = int(np.ceil(np.sqrt(n2)))
    out = []
    for n in itertools.product(range(-r, r + 1), repeat=3):
        if sum(c * c for c in n) == n2 and n > (0, 0, 0):
            out.append(n)
    return out


def mode_energies(pos, vel, box_length, n):
    """(longitudinal, transverse per component) |j_k|^2 / (N T) of mode n, velocities taken
    relative to their mean, T = <|v|^2> / 3 of those (grangas.measure.mode_energies, the C++
    of the free-cooling protocol's mode temperatures)."""
    from grangas import measure

    return measure.mode_energies(np.asarray(pos, float), np.asarray(vel, float), box_length, n)


def final_state(run_dir):
    """(positions, velocities, box length) of a run's final.h5, by the package's H5MD reader."""
    from grangas.trajectory import read_frames

    last = read_frames(Path(run_dir) / "final.h5")[-1]
    return last.positions, last.velocities, last.box_length


def table(run_dirs):
    """Markdown: per run and shell |n|^2, the mean and the largest mode energy over N T."""
    out = ["| run | \\|n\\|² | modes | longitudinal: mean, max | transverse: mean, max |",
           "|---|---|---|---|---|"]
    for run in run_dirs:
        pos, vel, box = final_state(run)
        for n2 in SHELLS:
            modes = shell_modes(n2)
            e = np.array([mode_energies(pos, vel, box, n) for n in modes])
            out.append(f"| {Path(run).name} | {n2} | {len(modes)} | {e[:, 0].mean():.2f}, "
                       f"{e[:, 0].max():.2f} | {e[:, 1].mean():.2f}, {e[:, 1].max():.2f} |")
    return "\n".join(out) + "\n"
