"""grangas.theory is `grangas theory`; grangas.measure gives, on the arrays of a data set, the
numbers results.h5 holds for it (the same samplers)."""
import json

import numpy as np
import pytest

import grangas
from conftest import TINY, cli


@pytest.mark.parametrize("e,nu,T,F", [(0.5, 0.214, None, None), (0.1, 0.0428, 1.3, None),
                                      (0.9, 0.3, None, 0.7), (1.0, 0.1, 2.0, None)])
def test_report_is_the_cli_json(exe, e, nu, T, F):
    args = ["theory", "-e", e, "-n", nu] + (["-T", T] if T else []) + (["-F", F] if F else [])
    want = json.loads(cli(exe, *args, "--json").stdout)
    assert grangas.theory.report(e, nu, temperature=T, strength=F) == want
    assert grangas.theory.report_text(e, nu, T, F) == cli(exe, *args).stdout


def test_functions_are_vectorised_and_agree_with_the_report():
    e = np.linspace(0, 1, 11)
    a2 = grangas.theory.a2_hs(e)
    assert a2.shape == (11,) and a2[-1] == 0.0
    r = grangas.theory.report(0.3, 0.2)
    assert grangas.theory.a2_hs(0.3) == r["a2_hs"] and grangas.theory.a2_mm(0.3) == r["a2_mm"]
    assert grangas.theory.chi(0.2) == r["chi"]
    assert grangas.theory.compressibility_factor(0.3, 0.2) == r["pressure"]
    assert grangas.theory.two_term_linear(0.3)["a2"] == r["a2_two_term"]
    # S_2(x) = 15/8 - 5x/2 + x^2/2 (Eq. 8)
    assert grangas.theory.sonine(2, 2.0) == pytest.approx(15 / 8 - 5 + 2, abs=1e-15)
    assert grangas.theory.sonine_coefficients(2) == [15 / 8, -5 / 2, 1 / 2]
    assert abs(grangas.theory.a2_hs(grangas.theory.E_CROSSOVER)) < 1e-15
    with pytest.raises(grangas.InputError):
        grangas.theory.report(1.5, 0.2)


def test_samplers_on_a_maxwellian():
    # N Gaussian velocities: a2 = <S_2>/(15/8) has standard error 1/sqrt(15 N / 8) = 0.0016 at
    # N = 2e5 (Var S_2 = 15/8 under f_MB); 5 standard errors = 0.008.
    v = np.random.default_rng(7).normal(size=(200_000, 3)) * 1.7 + [0.3, 0, 0]
    mean, T = grangas.measure.thermal_state(v)
    assert T == pytest.approx(1.7 ** 2, rel=0.01) and mean[0] == pytest.approx(0.3, abs=0.02)
    s = grangas.measure.sonine(v, order=4)
    assert abs(s["orthogonality"][0]) < 1e-12  # a_1 = 0 by construction of T (Eq. 19 note)
    assert abs(s["orthogonality"][1]) < 0.008
    assert np.allclose(s["orthogonality"], s["recursion"], atol=1e-10)  # Eq. 20 = Eq. 21
    d = grangas.measure.speed_distribution(v)
    assert np.sum(d["f"]) * 0.1 == pytest.approx(1.0, abs=1e-4)
    # g(c) of Eq. 18 against exact MB bin masses: |g| ~ 1/sqrt(counts) near the peak
    peak = d["counts"] > 5000
    assert np.all(np.abs(d["g"][peak]) < 5 / np.sqrt(d["counts"][peak]))


def test_samplers_reproduce_results_h5(tmp_path):
    cfg = grangas.Config(TINY, output={"snapshots": True})
    run = grangas.run(cfg, out=tmp_path / "m", progress=False)
    frames = run.trajectory(engine_order=True)  # the order the run's sums ran in
    f, g = run.curve("distribution/f"), run.curve("distribution/g")
    a = run.curve("sonine/orthogonality")
    par = run.curve("correlation/parallel")
    for k, fr in enumerate(frames):
        d = grangas.measure.speed_distribution(fr.velocities, cfg["measure.speed_bin"],
                                               cfg["measure.speed_max"])
        assert np.array_equal(d["f"], f.per_set[k])
        assert np.array_equal(d["g"], g.per_set[k], equal_nan=True)
        s = grangas.measure.sonine(fr.velocities, cfg["measure.sonine_order"])
        assert np.array_equal(s["orthogonality"], a.per_set[k])
        c = grangas.measure.velocity_correlation(fr.positions, fr.velocities, fr.box_length, cfg)
        assert np.array_equal(c["r"], par.axis)
        assert np.allclose(c["parallel"], par.per_set[k], rtol=1e-12, atol=1e-14,
                           equal_nan=True)


def test_blocking_on_ar1_gives_the_known_standard_error():
    # AR(1) x_t = phi x_{t-1} + noise: tau_int = (1 + phi) / (2 (1 - phi)), and the standard
    # error of the mean is std sqrt(2 tau_int / n) (Flyvbjerg & Petersen 1989).
    rng = np.random.default_rng(12)
    phi, n = 0.8, 1 << 15
    x = np.empty(n)
    x[0] = rng.normal() / np.sqrt(1 - phi * phi)
    for t in range(1, n):
        x[t] = phi * x[t - 1] + rng.normal()
    b = grangas.measure.blocking(x)
    tau = (1 + phi) / (2 * (1 - phi))
    exact = np.sqrt(1 / (1 - phi * phi)) * np.sqrt(2 * tau / n)
    assert b["n"] == n and b["mean"] == pytest.approx(np.mean(x), rel=1e-12)
    assert b["std"] == pytest.approx(np.std(x, ddof=1), rel=1e-12)
    assert b["correlated"] and b["converged"]
    assert abs(b["se"] - exact) < 4 * b["se_err"]
    assert abs(b["tau_int"] - tau) < 4 * 2 * tau * b["se_err"] / b["se"]


def test_fit_power_law_finds_the_exponent():
    r = np.linspace(1.0, 30.0, 150)
    y = 0.7 * r ** -1.3
    f = grangas.measure.fit_power_law(r, y, 0.01 * y, 2.0, 20.0)
    assert f["ok"] and f["alpha"] == pytest.approx(0.3, abs=1e-9)
    assert f["amplitude"] == pytest.approx(0.7, rel=1e-9)
    assert f["points"] == int(np.sum((r >= 2.0) & (r <= 20.0)))
