"""grangas.theory: the kinetic theory of src/theory (docs/theory.md), vectorised over numpy.

The same functions as ``grangas theory``: :func:`report` is its ``--json`` output as a dict.
Units: sphere diameter sigma = 1 and mass m = 1, so a temperature T is in m (sigma/time)^2 and
a rate in 1/time; ``c = v / sqrt(2T)``; three dimensions unless ``d`` says so. Equation numbers
are those of Moon, Shattuck & Swift, PRE 64, 031303 (2001). Every function whose arguments are
numbers also takes numpy arrays (broadcast) and then returns an array.
"""
import json
import math
from typing import Optional, Union

import numpy as np
from numpy.typing import ArrayLike

from ._core import core

__all__ = ["NU0", "BOX_LENGTH_PAPER", "N_NU0_PAPER", "E_CROSSOVER", "CLOSE_PACKING",
           "a2_hs", "a2_hs_as_printed", "a2_mm", "chi", "collision_frequency",
           "compressibility_factor", "cooling_rate", "dissipation_parameter", "f_mb",
           "kick_variance", "maxwell_exact", "mean_collision_time", "mixture", "noise_strength",
           "number_density", "report", "report_text", "sonine", "sonine_coefficients",
           "sonine_mb_norm", "sonine_norm", "sonine_series", "temperature_from_strength",
           "temperature_ratios", "two_term_linear", "two_term_nonlinear"]

_t = core.theory
_Number = Union[float, np.ndarray]

#: Box side of the paper's dilute system (sigma).
BOX_LENGTH_PAPER = 105.3
#: Spheres of the paper's dilute system.
N_NU0_PAPER = 95495
#: The paper's dilute volume fraction nu_0 = N pi / (6 L^3) = 0.0429 (its figures label
#: densities in units of nu_0; the paper rounds it to 4.29 %).
NU0 = N_NU0_PAPER * math.pi / (6.0 * BOX_LENGTH_PAPER ** 3)
#: Restitution 1/sqrt(2) at which a2 of Eq. 12 changes sign.
E_CROSSOVER = _t.A2_CROSSOVER
#: Volume fraction of close-packed spheres, pi / sqrt(18).
CLOSE_PACKING = _t.CLOSE_PACKING


def chi(nu: ArrayLike) -> _Number:
    """Carnahan-Starling pair correlation at contact, chi = (1 - nu/2) / (1 - nu)^3.

    Parameters
    ----------
    nu : float or array
        Volume fraction, 0 <= nu < 1.

    Returns
    -------
    float or array
        chi (dimensionless); 1 at nu = 0.
    """
    return _t.chi(nu)


def number_density(nu: ArrayLike) -> _Number:
    """Number density n = 6 nu / pi of unit spheres, in 1/sigma^3.

    Parameters
    ----------
    nu : float or array
        Volume fraction.
    """
    return _t.number_density(nu)


def collision_frequency(nu: ArrayLike, temperature: ArrayLike, a2: ArrayLike = 0.0) -> _Number:
    """Enskog collision frequency per particle, omega_E = 4 n chi sqrt(pi T) (1 - a2/16).

    Parameters
    ----------
    nu : float or array
        Volume fraction.
    temperature : float or array
        Granular temperature T of Eq. 6, in m (sigma/time)^2.
    a2 : float or array, optional
        Second Sonine coefficient of the distribution (Eq. 10); 0 is the Maxwellian.

    Returns
    -------
    float or array
        Collisions per particle per unit time (1/time; each collision counts for both
        partners). The paper's nu_coll; 1/omega_E is the mean collision time tau, the time
        unit of every interval of a config.
    """
    return _t.collision_frequency(nu, temperature, a2)


def mean_collision_time(nu: ArrayLike, temperature: ArrayLike, a2: ArrayLike = 0.0) -> _Number:
    """Enskog mean collision time tau = 1 / omega_E (see :func:`collision_frequency`), in
    sigma sqrt(m/T0)."""
    return _t.mean_collision_time(nu, temperature, a2)


def compressibility_factor(e: ArrayLike, nu: ArrayLike) -> _Number:
    """Enskog compressibility factor Z = p / (n T) = 1 + 2 (1 + e) nu chi (dimensionless).

    Parameters
    ----------
    e : float or array
        Normal restitution coefficient, 0 <= e <= 1.
    nu : float or array
        Volume fraction.
    """
    return _t.compressibility_factor(e, nu)


def cooling_rate(e: ArrayLike, nu: ArrayLike, temperature: ArrayLike,
                 a2: ArrayLike = 0.0) -> _Number:
    """Collisional cooling rate zeta, dT/dt = -zeta T: zeta = (1 - e^2) omega_M / 3
    (1 + 3 a2 / 16), with omega_M the Maxwellian (a2 = 0) Enskog collision frequency.

    Parameters
    ----------
    e : float or array
        Normal restitution coefficient.
    nu : float or array
        Volume fraction.
    temperature : float or array
        T of Eq. 6, in m (sigma/time)^2.
    a2 : float or array, optional
        Second Sonine coefficient (its first-order correction of the energy loss).

    Returns
    -------
    float or array
        zeta in 1/time.
    """
    return _t.cooling_rate(e, nu, temperature, a2)


def noise_strength(e: ArrayLike, nu: ArrayLike, temperature: ArrayLike,
                   a2: ArrayLike = 0.0) -> _Number:
    """White-noise strength F of Eq. 3 that holds the gas at `temperature`: 2F = zeta(T) T.

    The paper's Eq. 4 kick carries sqrt(F') with F' = 2F (docs/theory.md); this is the F
    of Eq. 3, the one ``forcing.strength`` takes.

    Parameters
    ----------
    e, nu, temperature, a2 : float or array
        As in :func:`cooling_rate`.

    Returns
    -------
    float or array
        F in T per unit time, m sigma^2 / time^3.
    """
    return _t.noise_strength(e, nu, temperature, a2)


def temperature_from_strength(e: ArrayLike, nu: ArrayLike, strength: ArrayLike,
                              a2: ArrayLike = 0.0) -> _Number:
    """The steady temperature T = (2F / zeta(T = 1))^(2/3) that noise of strength F (Eq. 3)
    holds: the inverse of :func:`noise_strength`. An elastic gas (e = 1) has none
    (raises ``grangas.InputError``)."""
    return _t.temperature_from_strength(e, nu, strength, a2)


def kick_variance(strength: ArrayLike, interval: ArrayLike) -> _Number:
    """Variance per velocity component, 2 F dt, of one kick of Eq. 4 that carries the noise of
    strength F (Eq. 3) over the interval dt (time)."""
    return _t.kick_variance(strength, interval)


def a2_hs(e: ArrayLike, d: int = 3) -> _Number:
    """a2 of heated inelastic hard spheres, Eq. 12 with van Noije & Ernst's (1 - e) in place of
    the printed (1 - e^2): 16 (1 - e)(1 - 2e^2) / (73 + 56d - 24ed - 105e + 30(1 - e)e^2)
    (docs/theory.md derives it).

    Parameters
    ----------
    e : float or array
        Normal restitution coefficient.
    d : int, optional
        Dimension, 2 or 3.
    """
    return _t.a2_hs(d, e)


def a2_hs_as_printed(e: ArrayLike, d: int = 3) -> _Number:
    """Eq. 12 exactly as printed, with (1 - e^2): only to show the misprint (see
    :func:`a2_hs`)."""
    return _t.a2_hs_as_printed(d, e)


def a2_mm(e: ArrayLike) -> _Number:
    """a2 of pseudo-Maxwell molecules to first order, Eq. 16: (1 - e^2)^2 / 4 = 4 epsilon^2."""
    return _t.a2_mm(e)


def dissipation_parameter(e: ArrayLike) -> _Number:
    """epsilon = (1 - e^2) / 4, the expansion parameter of Eq. 13."""
    return _t.dissipation_parameter(e)


def sonine(k: ArrayLike, x: ArrayLike) -> _Number:
    """The Sonine polynomial S_k(x) of Eq. 8 (lower parameter 1/2); the argument is x = c^2.

    Parameters
    ----------
    k : int or array of int
        Order, k >= 0.
    x : float or array
        c^2 (dimensionless).
    """
    return _t.sonine(k, x)


def sonine_norm(k: int) -> float:
    """The right-hand side of Eq. 9, (1/2) (1/2 + k)! / k!: the integral of
    c^2 exp(-c^2) S_k(c^2)^2 over c from 0 to infinity."""
    return _t.sonine_norm(k)


def sonine_mb_norm(k: int) -> float:
    """<S_k(c^2)^2> under f_MB (Eq. 11): the prefactor of Eq. 20, a_k = <S_k> / that."""
    return _t.sonine_mb_norm(k)


def sonine_coefficients(k: int) -> list:
    """[c_0, ..., c_k] with S_k(x) = sum_p c_p x^p (Eq. 8), as floats (exact rationals in
    src/theory)."""
    return _t.sonine_coefficients(k)


def two_term_linear(e: float) -> dict:
    """a2 and a3 of heated hard spheres from the two-term Sonine theory, both moment balances
    linearised in (a2, a3) (docs/theory.md).

    Returns
    -------
    dict
        ``{"a2": float, "a3": float, "converged": bool}``.
    """
    return _t.two_term_linear(e)


def two_term_nonlinear(e: float) -> dict:
    """a2 and a3 of heated hard spheres from the two-term Sonine theory with every term of
    the truncated distribution kept; a dict as :func:`two_term_linear`."""
    return _t.two_term_nonlinear(e)


def maxwell_exact(e: float) -> dict:
    """a2 and a3 of heated pseudo-Maxwell molecules, exact for that model (docs/theory.md);
    a dict as :func:`two_term_linear`. Eq. 16 is its first order in epsilon."""
    return _t.maxwell_exact(e)


def report(restitution: float, volume_fraction: float, temperature: Optional[float] = None,
           strength: Optional[float] = None) -> dict:
    """``grangas theory --json`` as a dict: every closed form at one state point (keys in
    theory/report.hpp and docs/theory.md).

    Parameters
    ----------
    restitution : float
        e.
    volume_fraction : float
        nu.
    temperature : float, optional
        T (default 1), or give `strength` instead.
    strength : float, optional
        F of Eq. 3; the steady T is then :func:`temperature_from_strength`.
    """
    return json.loads(_t.report_json(restitution, volume_fraction, temperature, strength))


def report_text(restitution: float, volume_fraction: float, temperature: Optional[float] = None,
                strength: Optional[float] = None) -> str:
    """``grangas theory`` as text: the table :func:`report` holds."""
    return _t.report_text(restitution, volume_fraction, temperature, strength)


def mixture(species, restitution, volume_fraction: float,
            temperature: Optional[float] = None, strength: Optional[float] = None) -> dict:
    """The mixture theory of ``grangas theory --species ... --json`` as a dict: BMCSL contact
    values, Garzo-Dufty cooling rates in the Maxwellian approximation and the temperature
    ratios T_s / T of free cooling (``["cooling"]["temperature_ratio"]``) and of the steady
    state heated by the equal random force (``["heated"]["temperature_ratio"]``, the balance
    (3/2) zeta_s T_s = 3 F / m_s; None when every e = 1). docs/mixtures.md derives them.

    Parameters
    ----------
    species : sequence of (float, float, float)
        One ``(diameter, mass, fraction)`` per species; the fractions sum to 1.
    restitution : float or array
        One e for every pair, or the K x K symmetric table e_st.
    volume_fraction : float
        nu = sum_s n_s pi sigma_s^3 / 6.
    temperature : float, optional
        The mixture's T = sum_s x_s T_s (default 1), or give `strength` instead.
    strength : float, optional
        F of Eq. 3; T is then the heated steady one.
    """
    species = [[float(x) for x in s] for s in species]
    k = len(species)
    e = np.asarray(restitution, dtype=float)
    table = np.full((k, k), float(e)) if e.ndim == 0 else e.reshape(k, k)
    return json.loads(_t.mixture_json(species, table.ravel().tolist(), volume_fraction,
                                      temperature, strength))


def temperature_ratios(species, restitution, volume_fraction: float,
                       heated: bool = False) -> np.ndarray:
    """T_s / T per species (sum_s x_s T_s / T = 1), from :func:`mixture`.

    Parameters
    ----------
    species, restitution, volume_fraction
        As :func:`mixture`.
    heated : bool
        False: free cooling (all zeta_s equal); True: heated by the equal random force
        (m_s zeta_s T_s equal). An elastic mixture has no heated state: ValueError.
    """
    r = mixture(species, restitution, volume_fraction)
    key = "heated" if heated else "cooling"
    if r[key] is None:
        raise ValueError("an elastic mixture has no heated steady state")
    return np.asarray(r[key]["temperature_ratio"])


def f_mb(c: ArrayLike) -> np.ndarray:
    """The Maxwell-Boltzmann speed distribution in c, Eq. 11: (4 / sqrt(pi)) c^2 exp(-c^2)
    (integrates to 1 over c >= 0).

    Parameters
    ----------
    c : float or array
        Scaled speed ``|v - <v>| / sqrt(2T)``.
    """
    c = np.asarray(c, dtype=float)
    return 4.0 / math.sqrt(math.pi) * c * c * np.exp(-c * c)


def sonine_series(c: ArrayLike, coefficients: dict) -> np.ndarray:
    """g(c) = sum_k a_k S_k(c^2): the deviation from Maxwell-Boltzmann of Eq. 14 (Eq. 10 with
    more terms), for ``{k: a_k}``; f(c) = f_mb(c) (1 + g(c)).

    Parameters
    ----------
    c : float or array
        Scaled speed.
    coefficients : dict
        ``{k: a_k}``, e.g. ``{2: a2_hs(0.5)}``.
    """
    c = np.asarray(c, dtype=float)
    g = np.zeros_like(c)
    for k, a in coefficients.items():
        g = g + a * sonine(k, c * c)
    return g


def __dir__():
    return __all__
