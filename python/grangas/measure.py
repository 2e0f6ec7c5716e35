"""grangas.measure: the samplers of src/measure on your own numpy arrays (docs/python.md).

Velocities and positions are (N, 3) float arrays in the units of grangas (sphere diameter
sigma = 1, mass m = 1). Given the particles in the order a run measured them, the numbers are
those that summary.json and results.h5 hold for the same data set, bit for bit. Equation numbers
are those of Moon, Shattuck & Swift, PRE 64, 031303 (2001).
"""
from typing import Sequence, Union

import numpy as np
from numpy.typing import ArrayLike

from ._core import core
from .config import Config
from .estimate import Estimate

__all__ = ["blocking", "fit_power_law", "mb_bin_probability", "mode_energies",
           "scaled_speeds_squared", "sonine", "speed_distribution", "thermal_state",
           "velocity_correlation"]

_m = core.measure


def thermal_state(velocities: ArrayLike) -> tuple:
    """The mean velocity and the granular temperature of Eq. 6.

    Parameters
    ----------
    velocities : (N, 3) array
        Velocities in sigma/time.

    Returns
    -------
    tuple
        ``(mean_velocity, T)``: <v> (3 floats) and ``T = <|v - <v>|^2> / 3`` in m (sigma/time)^2.
    """
    return _m.thermal_state(velocities)


def scaled_speeds_squared(velocities: ArrayLike) -> np.ndarray:
    """``c^2 = |v - <v>|^2 / (2T)`` of every particle (the argument of the Sonine polynomials,
    Eq. 8), dimensionless."""
    return _m.scaled_speeds_squared(velocities)


def mb_bin_probability(c0: ArrayLike, c1: ArrayLike) -> Union[float, np.ndarray]:
    """The exact Maxwell-Boltzmann mass of the speed bin [c0, c1): the integral of f_MB of
    Eq. 11, the denominator of g(c) in Eq. 18."""
    return _m.mb_bin_probability(c0, c1)


def speed_distribution(velocities: ArrayLike, speed_bin: float = 0.1,
                       speed_max: float = 6.0) -> dict:
    """The speed distribution of one data set, as results.h5's distribution group.

    Parameters
    ----------
    velocities : (N, 3) array
        Velocities.
    speed_bin : float, optional
        Bin width in ``c = |v - <v>| / sqrt(2T)`` (``measure.speed_bin``).
    speed_max : float, optional
        Upper end of the bins in c (``measure.speed_max``).

    Returns
    -------
    dict
        ``c`` (bin centres), ``c_edges``, ``f`` (Eq. 22: counts / (N dc), integrates to 1),
        ``g`` (Eq. 18 with exact bin integrals of f_MB: the deviation from Maxwell-Boltzmann),
        ``f_tilde`` (f / (4 pi c^2) normalised to its maximum, Fig. 9), ``counts``, and the
        totals ``total`` and ``overflow`` (particles beyond ``speed_max``).
    """
    return _m.speed_distribution(velocities, speed_bin, speed_max)


def sonine(velocities: ArrayLike, order: int = 5) -> dict:
    """The Sonine coefficients a_1 ... a_K of one data set.

    Parameters
    ----------
    velocities : (N, 3) array
        Velocities.
    order : int, optional
        K, the highest order (``measure.sonine_order``, 2 to 12).

    Returns
    -------
    dict
        ``orthogonality`` (a_k by Eq. 20, sample means over the particles: what summary.json's
        ``sonine`` reports), ``recursion`` (a_k from the moments by Eq. 21) and ``moments``
        (<c^2k>), arrays of K values for k = 1 ... K; a_1 is 0 up to round-off.
    """
    return _m.sonine(velocities, order)


def velocity_correlation(positions: ArrayLike, velocities: ArrayLike, box_length: float,
                         config: Union[Config, dict, None] = None) -> dict:
    """The parallel velocity correlation ``<v1|| v2||>(r) / T`` (Eqs. 23-25) and g(r) of one data
    set, with the [measure] settings of `config` (a Config, a dict or None for the defaults).

    Parameters
    ----------
    positions, velocities : (N, 3) arrays
        Positions in [0, L) (sigma) and velocities.
    box_length : float
        L, the side of the periodic cube (sigma).
    config : Config or dict, optional
        Its ``measure`` table: ``r_max``, ``shell_width``, ``exact_range``, ``fft_spacing``.

    Returns
    -------
    dict
        The arrays of results.h5's correlation group for one data set: ``r``, ``parallel``
        (all pairs, in units of T: twice the paper's ``<c1|| c2||>``), ``g`` (g(r)), and
        ``pre`` / ``post`` (approaching / separating pairs, Figs. 12-13) and their
        ``pre_fraction`` on ``r_exact``.
    """
    cfg = config if isinstance(config, Config) else Config(config)
    return _m.velocity_correlation(positions, velocities, float(box_length), cfg.to_toml())


def fit_power_law(r: ArrayLike, y: ArrayLike, sigma: ArrayLike, r_lo: float = 2.0,
                  r_hi: float = 20.0) -> dict:
    """alpha of y = B r^-(1+alpha) on [r_lo, r_hi], weighted by 1/sigma^2: the fit behind
    summary.json's ``correlation.alpha`` (Sec. IV B, Fig. 10; src/measure/fits.cpp).

    Parameters
    ----------
    r, y : arrays
        Distances (sigma) and the correlation there.
    sigma : array
        Errors of y; empty or non-finite: an unweighted fit.
    r_lo, r_hi : float, optional
        The window (sigma).

    Returns
    -------
    dict
        ``ok``, ``alpha``, ``alpha_err``, ``amplitude`` (B), ``chi2_dof``, ``points``.
    """
    return _m.fit_power_law(r, y, sigma, float(r_lo), float(r_hi))


def blocking(x: ArrayLike) -> Estimate:
    """The blocking analysis (Flyvbjerg & Petersen 1989) of a series of per-data-set values,
    as summary.json reports every number (src/measure/blocking.cpp).

    Parameters
    ----------
    x : array
        One value per data set, in run order (a ``per_set`` column of results.h5).

    Returns
    -------
    Estimate
        It prints as mean ± se; its keys: ``mean``, ``std`` (over data sets, the paper's
        error bars), ``se`` (standard error of the mean allowing for correlated data sets)
        with its uncertainty ``se_err``, ``tau_int``, ``lag1``, ``n`` and the flags
        ``correlated`` and ``converged``.
    """
    return Estimate(_m.blocking(x))


def mode_energies(positions: ArrayLike, velocities: ArrayLike, box_length: float,
                  n: Sequence[int]) -> tuple:
    """The energy of one Fourier mode of the momentum density over the equipartition level.

    ``j_k = sum_i (v_i - <v>) exp(-i k.r_i)`` with ``k = 2 pi n / L``; the energies are
    ``|j_k|^2 / (N T)`` along k and across it (measure/fourier_modes.hpp), each 1 on average
    for uncorrelated velocities. The free-cooling protocol's shear and longitudinal
    temperatures are these modes along the axes.

    Parameters
    ----------
    positions, velocities : (N, 3) arrays
        Positions (sigma) and velocities.
    box_length : float
        L (sigma).
    n : three ints
        The mode's wave numbers, not all 0.

    Returns
    -------
    tuple
        ``(longitudinal, transverse per component)``, dimensionless.
    """
    return _m.mode_energies(positions, velocities, float(box_length), tuple(int(x) for x in n))


def __dir__():
    return __all__
