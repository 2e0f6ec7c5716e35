"""grangas.theory: the kinetic theory of src/theory (docs/theory.md), vectorised over numpy.

The same functions as ``grangas theory``: ``report(e, nu, temperature=, strength=)`` is its
``--json`` output as a dict. Units sigma = m = 1; c = v / sqrt(2T); 3D unless ``d`` says so.
"""
import json
import math

import numpy as np

from ._core import core

_t = core.theory

# The paper's dilute system nu_0: N = 95,495 spheres in a cube of side 105.3 (it rounds nu_0
# to 4.29 %); its figures label densities in units of nu_0.
BOX_LENGTH_PAPER = 105.3
N_NU0_PAPER = 95495
NU0 = N_NU0_PAPER * math.pi / (6.0 * BOX_LENGTH_PAPER ** 3)

# Restitution at which a2_HS changes sign, 1/sqrt(2).
E_CROSSOVER = _t.A2_CROSSOVER
CLOSE_PACKING = _t.CLOSE_PACKING

chi = _t.chi  # Carnahan-Starling contact value (1 - nu/2) / (1 - nu)^3
number_density = _t.number_density
collision_frequency = _t.collision_frequency  # (nu, T, a2=0): Enskog, with the a2 factor
mean_collision_time = _t.mean_collision_time
compressibility_factor = _t.compressibility_factor  # (e, nu): Z = p / (n T)
cooling_rate = _t.cooling_rate
noise_strength = _t.noise_strength  # (e, nu, T, a2=0): steady Eq. 3 F
temperature_from_strength = _t.temperature_from_strength
kick_variance = _t.kick_variance
a2_mm = _t.a2_mm  # Eq. 16
dissipation_parameter = _t.dissipation_parameter
sonine = _t.sonine  # (k, x): S_k(x) of Eq. 8
sonine_norm = _t.sonine_norm
sonine_mb_norm = _t.sonine_mb_norm
sonine_coefficients = _t.sonine_coefficients
two_term_linear = _t.two_term_linear  # (e) -> {"a2", "a3", "converged"}
two_term_nonlinear = _t.two_term_nonlinear
maxwell_exact = _t.maxwell_exact


def a2_hs(e, d=3):
    """Eq. 12 with van Noije & Ernst's (1 - e) in place of the printed (1 - e^2)."""
    return _t.a2_hs(d, e)


def a2_hs_as_printed(e, d=3):
    """Eq. 12 exactly as printed: only to show the misprint."""
    return _t.a2_hs_as_printed(d, e)


def report(restitution, volume_fraction, temperature=None, strength=None):
    """``grangas theory --json`` as a dict (keys in theory/report.hpp)."""
    return json.loads(_t.report_json(restitution, volume_fraction, temperature, strength))


def report_text(restitution, volume_fraction, temperature=None, strength=None):
    """``grangas theory`` as text."""
    return _t.report_text(restitution, volume_fraction, temperature, strength)


def f_mb(c):
    """Eq. 11, (4 / sqrt(pi)) c^2 exp(-c^2): the Maxwell-Boltzmann speed distribution in c."""
    c = np.asarray(c, dtype=float)
    return 4.0 / math.sqrt(math.pi) * c * c * np.exp(-c * c)


def sonine_series(c, coefficients):
    """g(c) = sum_k a_k S_k(c^2) for {k: a_k} (Eq. 19 truncated), with the bound S_k."""
    c = np.asarray(c, dtype=float)
    g = np.zeros_like(c)
    for k, a in coefficients.items():
        g = g + a * sonine(k, c * c)
    return g
