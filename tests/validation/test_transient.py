"""The transient table (validation/grangas_validation/transient.py): its power-law fit is the
summary's (src/measure/fits.cpp through grangas.measure) — exact on an exact power law, and over
all data sets of a real run it gives the summary's alpha; its T and a2 over all data sets are the
summary's means with the summary's blocking standard errors."""
import json
import math

import numpy as np
import pytest

import grangas
from grangas_validation import transient as tr


def test_power_law_is_exact_on_an_exact_power_law():
    r = np.linspace(1.0, 30.0, 120)
    y = 3.0 * r ** -1.4
    alpha, err, chi = tr.power_law(r, y, 0.01 * y, 2.0, 20.0)
    assert alpha == pytest.approx(0.4, abs=1e-9) and chi < 1e-12
    # The error follows the given standard errors (chi2/dof < 1 does not shrink it).
    assert tr.power_law(r, y, 0.02 * y, 2.0, 20.0)[1] == pytest.approx(2 * err, rel=1e-9)
    # Outside the window the curve may do anything: it is not fitted.
    y2 = np.where(r < 2.0, -5.0, y)
    assert tr.power_law(r, y2, 0.01 * y, 2.0, 20.0)[0] == pytest.approx(0.4, abs=1e-9)


def test_all_data_sets_give_the_summary(tmp_path):
    cfg = {"system": {"n_particles": 1500, "restitution": 0.5, "volume_fraction": 0.2},
           "run": {"data_sets": 6, "equilibration": 5, "data_set_interval": 5, "seed": 3},
           "measure": {"threads": 1, "correlations": True}}
    grangas.run(cfg, out=tmp_path / "r", progress=False)
    s = json.loads((tmp_path / "r" / "summary.json").read_text())
    d = tr.per_set(tmp_path / "r")
    all_sets = tr.stats(d, 0, len(d["T"]))
    assert len(d["T"]) == 6
    assert all_sets["a2"][0] == pytest.approx(s["sonine"]["a2"]["mean"], rel=1e-12)
    assert all_sets["T"][0] == pytest.approx(s["temperature"]["mean"], rel=1e-12)
    # The errors are the summary's blocking standard errors, not std / sqrt(M).
    assert all_sets["a2"][1] == pytest.approx(s["sonine"]["a2"]["se"], rel=1e-9)
    assert all_sets["T"][1] == pytest.approx(s["temperature"]["se"], rel=1e-9)
    c = s["correlation"]
    assert math.isfinite(c["alpha"])
    assert all_sets["alpha"][0] == pytest.approx(c["alpha"], rel=1e-7)
    assert all_sets["alpha"][1] == pytest.approx(c["alpha_err"], rel=1e-6)
    text = tr.table([tmp_path / "r"], blocks=3, skip=2)
    assert text.count("\n| r |") == 5 and "(all)" in text and "3–6 (steady)" in text
    from grangas_validation import cli as reproduction
    out = tmp_path / "transient.md"
    assert reproduction.main(["transient", str(tmp_path / "r"), "--blocks", "3", "--skip", "2",
                              "--out", str(out)]) == 0
    assert out.read_text() == text


def _jackknife_replicas(phi, sets, reps, seed, step=0.25):
    """alpha and its jackknife error over `reps` replicas of `sets` curves 0.2 r^-1.4 with 4 %
    noise per shell, AR(1)-correlated from set to set with coefficient phi."""
    from grangas_validation.data import alpha_jackknife
    rng = np.random.default_rng(seed)
    r = np.arange(1.0, 30.0, step)
    y = 0.2 * r ** -1.4
    alphas, ses = [], []
    for _ in range(reps):
        e = rng.standard_normal((sets, len(r)))
        x = np.empty_like(e)
        x[0] = e[0]
        for t in range(1, sets):
            x[t] = phi * x[t - 1] + math.sqrt(1 - phi * phi) * e[t]
        a, se = alpha_jackknife(r, y * (1 + 0.04 * x), (2.0, 20.0))
        alphas.append(a)
        ses.append(se)
    return np.array(alphas), np.array(ses)


def test_alpha_jackknife_error_is_the_spread_of_alpha_over_replicas():
    # Independent sets: the jackknife standard error of one replica's alpha (20 data sets) must
    # be the spread of alpha over 300 replicas. The std over 300 is known to ~4 %; one jackknife
    # se scatters by ~1/sqrt(2 * 19), so their mean over 300 is known to ~1 %: a 10 % band is
    # over 2 sigma of both.
    alphas, ses = _jackknife_replicas(0.0, 20, 300, 5)
    spread = np.std(alphas, ddof=1)
    assert np.mean(alphas) == pytest.approx(0.4, abs=3 * spread / math.sqrt(300) + 1e-3)
    assert np.mean(ses) == pytest.approx(spread, rel=0.10)


def test_alpha_jackknife_error_follows_correlated_data_sets():
    # Noise correlated from set to set (phi = 0.8, tau_int = 4.5 sets) over 50 sets: the
    # delete-one jackknife alone would be ~3 times too small; with the sqrt(2 tau_int) of the
    # per-set alphas the rms error must match the spread of alpha over 100 replicas (known to
    # ~7 %; the lag-1 estimate of tau scatters by ~40 % per run).
    alphas, ses = _jackknife_replicas(0.8, 50, 100, 9, step=0.5)
    ratio = math.sqrt(np.mean(np.square(ses))) / np.std(alphas, ddof=1)
    assert 0.75 < ratio < 1.3
