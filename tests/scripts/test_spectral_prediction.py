"""scripts/spectral_prediction.py: the OU-weighted integral of the quadratic response against
closed forms (single and two relaxation modes, the reduced model's Eq. 6-8), its extrapolation
rules against independent quadrature, and the reading of run folders."""
import math
import pathlib
import sys

import numpy as np
import pytest
from scipy.integrate import quad

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import spectral_prediction as sp  # noqa: E402


def mode(k, tau_d):
    return lambda w: k / (1.0 + (w * tau_d) ** 2)


def single_mode_velocity(k, tau_d, amplitude, tau):
    # docs/theory.md §2: <dz/dt> = K A^2 tau / (tau + tau_d) for Q = K / (1 + w^2 tau_d^2).
    return k * amplitude**2 * tau / (tau + tau_d)


def test_weight_integrates_to_the_variance():
    total, _ = quad(lambda w: sp.ou_weight(w, 3.0, 0.01), 0, np.inf)
    assert total == pytest.approx(9.0, rel=1e-8)


@pytest.mark.parametrize("tau", [3.15e-3, 0.03, 0.3])
def test_single_mode_reproduces_the_reduced_model(tau):
    tau_d, k, a = 0.1, -2.0e-5, 10.0
    w = np.geomspace(0.05 / tau_d, 200.0 / tau_d, 12)
    got = sp.spectral_velocity(w, mode(k, tau_d)(w), a, tau)["total"]
    # PCHIP in log w over 12 points and the two extrapolations: within 0.6 % here (linear
    # interpolation in log w would be 2-5 % off).
    assert got == pytest.approx(single_mode_velocity(k, tau_d, a, tau), rel=6e-3)


def test_two_modes_of_opposite_sign_add():
    a, tau = 10.0, 3.15e-3
    q = lambda w: mode(-3e-5, 0.04)(w) + mode(1e-5, 0.3)(w)
    w = np.geomspace(0.3, 3e4, 25)
    expected = single_mode_velocity(-3e-5, 0.04, a, tau) + single_mode_velocity(1e-5, 0.3, a, tau)
    # 0.1 % here (25 samples over five decades).
    assert sp.spectral_velocity(w, q(w), a, tau)["total"] == pytest.approx(expected, rel=2e-3)


def test_extrapolations_match_independent_quadrature():
    # Two samples (linear in log w between them): constant below, w^-2 above.
    a, tau = 10.0, 0.01
    w = np.array([5.0, 50.0])
    q = np.array([-4e-6, -1e-6])
    parts = sp.spectral_velocity(w, q, a, tau)
    weight = lambda x: sp.ou_weight(x, a, tau)
    inside_q = lambda x: np.interp(math.log(x), np.log(w), q)
    assert parts["below"] == pytest.approx(quad(lambda x: q[0] * weight(x), 0, w[0])[0], rel=1e-10)
    assert parts["inside"] == pytest.approx(quad(lambda x: inside_q(x) * weight(x), w[0], w[1])[0], rel=1e-5)
    tail = quad(lambda x: q[1] * (w[1] / x) ** 2 * weight(x), w[1], np.inf)[0]
    assert parts["above"] == pytest.approx(tail, rel=1e-8)
    assert parts["total"] == pytest.approx(parts["below"] + parts["inside"] + parts["above"])


def test_rejects_nonpositive_frequencies():
    with pytest.raises(ValueError):
        sp.spectral_velocity([0.0, 1.0], [1.0, 1.0], 1.0, 1.0)


def write_run(folder, forcing_type, amplitude, period, slope):
    folder.mkdir()
    (folder / "config.toml").write_text(
        "[forcing]\n"
        f"amplitude = [ {amplitude[0]}, {amplitude[1]}, {amplitude[2]} ]\n"
        f"period = {period}\n"
        f"type = '{forcing_type}'\n")
    t = np.linspace(0.0, 40.0, 401)
    rows = ["step,t,xc,yc,zc"] + [f"{i},{ti},0,0,{slope * ti + 0.3}" for i, ti in enumerate(t)]
    (folder / "trajectory.csv").write_text("\n".join(rows) + "\n")
    (folder / "summary.json").write_text('{"status": "completed"}')


def test_slope_is_not_biased_by_the_oscillation():
    t = np.linspace(25.0, 35.0, 2001)
    omega = 2 * math.pi / 0.3
    run = {"t": t, "zc": 1e-4 * t + 0.01 * np.cos(omega * t + 0.4) + 0.002 * np.sin(2 * omega * t)}
    assert sp.fitted_slope(run, 25.0, 35.0, omega) == pytest.approx(1e-4, rel=1e-9)
    # A bare line through the same data is 6.5 % off.
    assert abs(sp.fitted_slope(run, 25.0, 35.0) - 1e-4) > 5e-6


def test_reads_the_response_of_a_run_folder(tmp_path):
    write_run(tmp_path / "sin", "sinusoidal", [0.0, 4.0, 0.0], 0.1, -2.5e-4)
    write_run(tmp_path / "null", "none", [0.0, 0.0, 0.0], 1.0, 1.0e-4)
    baseline = sp.load(tmp_path / "null")
    axis, a_prime, period, u_sin, q = sp.quadratic_response(tmp_path / "sin", baseline, 25.0, 35.0)
    assert (axis, a_prime, period) == ("y", 4.0, 0.1)
    assert u_sin == pytest.approx(-3.5e-4, rel=1e-9)
    assert q == pytest.approx(2 * -3.5e-4 / 16.0, rel=1e-9)


def test_refuses_noise_runs_and_mixed_axes(tmp_path):
    write_run(tmp_path / "noise", "random", [10.0, 10.0, 0.0], 1.0, 0.0)
    with pytest.raises(ValueError, match="sinusoidal"):
        sp.quadratic_response(tmp_path / "noise", 0.0, 25.0, 35.0)
    write_run(tmp_path / "two", "sinusoidal", [10.0, 10.0, 0.0], 1.0, 0.0)
    with pytest.raises(ValueError, match="one nonzero"):
        sp.quadratic_response(tmp_path / "two", 0.0, 25.0, 35.0)


def test_refuses_diverged_and_short_runs(tmp_path):
    write_run(tmp_path / "diverged", "sinusoidal", [0.0, 10.0, 0.0], 3.0, 0.0)
    (tmp_path / "diverged" / "summary.json").write_text('{"status": "diverged"}')
    with pytest.raises(ValueError, match="not a completed run"):
        sp.quadratic_response(tmp_path / "diverged", sp.load(tmp_path / "diverged"), 25.0, 35.0)
    (tmp_path / "diverged" / "summary.json").unlink()  # still running
    with pytest.raises(ValueError, match="not a completed run"):
        sp.quadratic_response(tmp_path / "diverged", sp.load(tmp_path / "diverged"), 25.0, 35.0)
    write_run(tmp_path / "short", "sinusoidal", [0.0, 10.0, 0.0], 3.0, 0.0)
    with pytest.raises(ValueError, match="window"):
        sp.fitted_slope(sp.load(tmp_path / "short"), 25.0, 45.0)
