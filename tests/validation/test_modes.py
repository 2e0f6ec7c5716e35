"""The mode energies of validation/grangas_validation/modes.py: an imposed shear wave gives
its exact transverse energy, random (equilibrium-like) velocities give the equipartition level
1 within its statistical error, and the modes of a shell are one of each +-k pair."""
import math

import numpy as np
import pytest

from grangas_validation import modes as rm


def test_shells_count_one_of_each_pair():
    assert [len(rm.shell_modes(n2)) for n2 in rm.SHELLS] == [3, 6, 4, 3]
    assert all(sum(c * c for c in n) == 2 for n in rm.shell_modes(2))


def test_an_imposed_shear_wave_has_its_exact_energy():
    # v_x = A sin(k y) on a grid of positions (no noise): j_k = -i A N / 2 along x for
    # k = (0, 2 pi / L, 0), so the transverse energy per component is A^2 N / (8 T).
    L, m, A = 10.0, 20, 0.3
    g = (np.arange(m) + 0.5) * L / m
    pos = np.array(np.meshgrid(g, g, g, indexing="ij")).reshape(3, -1).T
    vel = np.zeros_like(pos)
    vel[:, 0] = A * np.sin(2 * np.pi * pos[:, 1] / L)
    n = len(pos)
    temp = float((vel ** 2).sum()) / (3 * n)  # A^2 / 6
    lon, tra = rm.mode_energies(pos, vel, L, (0, 1, 0))
    assert lon == pytest.approx(0, abs=1e-20)
    assert tra == pytest.approx(A * A * n / (8 * temp), rel=1e-12)
    # Along x the same wave has no component at k = (2 pi / L, 0, 0).
    assert rm.mode_energies(pos, vel, L, (1, 0, 0))[1] == pytest.approx(0, abs=1e-12)


def test_random_velocities_give_equipartition():
    # Each |j_k|^2 / (N T) per component of independent Gaussian velocities is exponential with
    # mean 1: over the 16 modes of the four shells, the longitudinal mean has a standard error
    # 1/4 and the transverse one (32 components) 1/sqrt(32).
    rng = np.random.default_rng(3)
    L, n = 20.0, 20000
    pos, vel = rng.uniform(0, L, (n, 3)), rng.normal(size=(n, 3))
    e = np.array([rm.mode_energies(pos, vel, L, k) for s in rm.SHELLS for k in rm.shell_modes(s)])
    assert len(e) == 16
    assert abs(e[:, 0].mean() - 1) < 4 / 4
    assert abs(e[:, 1].mean() - 1) < 4 / math.sqrt(32)
