"""grangas.measure: the samplers of src/measure on your own numpy arrays (docs/python.md).

Velocities and positions are (N, 3) float arrays in the units of grangas (sigma = m = 1).
The numbers are those that summary.json and results.h5 hold for the same data set.
"""
from ._core import core
from .config import Config

_m = core.measure

thermal_state = _m.thermal_state  # (velocities) -> (<v>, T of Eq. 6)
scaled_speeds_squared = _m.scaled_speeds_squared  # c^2 = |v - <v>|^2 / (2T)
mb_bin_probability = _m.mb_bin_probability


def speed_distribution(velocities, speed_bin=0.1, speed_max=6.0):
    """f(c) (Eq. 22), g(c) (Eq. 18, exact MB bin masses) and f~(c) (Fig. 9) of one data set:
    a dict of arrays c, c_edges, f, g, f_tilde, counts and the totals."""
    return _m.speed_distribution(velocities, speed_bin, speed_max)


def sonine(velocities, order=5):
    """a_1..a_K by Eq. 20 ("orthogonality") and Eq. 21 ("recursion"), and <c^2k> ("moments")."""
    return _m.sonine(velocities, order)


def velocity_correlation(positions, velocities, box_length, config=None):
    """<v1|| v2||>(r) / T (Eq. 25), g(r), and the approaching / separating split, with the
    [measure] settings of `config` (a Config, a dict or None for the defaults)."""
    cfg = config if isinstance(config, Config) else Config(config)
    return _m.velocity_correlation(positions, velocities, float(box_length), cfg.to_toml())


def fit_power_law(r, y, sigma, r_lo=2.0, r_hi=20.0):
    """alpha of y = B r^-(1+alpha) on [r_lo, r_hi], weighted by 1/sigma^2 (sigma empty or
    non-finite: unweighted): the fit of src/measure/fits.cpp behind summary.json's
    correlation.alpha (Fig. 10). A dict of ok, alpha, alpha_err, amplitude, chi2_dof, points."""
    return _m.fit_power_law(r, y, sigma, float(r_lo), float(r_hi))


def blocking(x):
    """The blocking analysis (Flyvbjerg & Petersen 1989) of src/measure/blocking.cpp, as
    summary.json reports every number: mean, std over data sets, the standard error se with its
    uncertainty se_err, tau_int, and the flags correlated and converged."""
    return _m.blocking(x)


def mode_energies(positions, velocities, box_length, n):
    """(longitudinal, transverse per component) ``|j_k|^2 / (N T)`` of the momentum-density
    mode ``j_k = sum_i (v_i - <v>) exp(-i k.r_i)``, k = 2 pi n / L (n three integers, not all
    0), over the equipartition level N T: each is 1 on average for uncorrelated velocities. The
    free-cooling protocol's shear and longitudinal temperatures are these modes along the axes."""
    return _m.mode_energies(positions, velocities, float(box_length), tuple(int(x) for x in n))
