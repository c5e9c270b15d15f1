"""scripts/paired_difference.py on synthetic pairs: shared swings cancel, a known rise of the
difference comes back over the window and both halves, a rise that changes between the halves
shows in the error bar, and a window the runs do not cover is refused."""
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import paired_difference as pd  # noqa: E402


def test_shared_swings_cancel_and_the_rise_comes_back():
    t = np.linspace(0.0, 30.0, 3001)
    swings = 1e-3 * np.sin(7.0 * t) + 5e-4 * np.cos(2.3 * t)
    z_a = -1.4e-4 * t + swings
    # B on its own sampling (interpolated onto A's), offset by a constant and rising 2.5e-5 faster.
    t_b = np.linspace(0.0, 30.0, 6001)
    z_b = -2e-3 - 1.15e-4 * t_b + 1e-3 * np.sin(7.0 * t_b) + 5e-4 * np.cos(2.3 * t_b)
    r = pd.paired_change(t, z_a, t_b, z_b, (5.0, 30.0))
    assert r["change"] == pytest.approx(2.5e-5, rel=1e-4)
    assert r["first_half"] == pytest.approx(2.5e-5, rel=1e-3)
    assert r["second_half"] == pytest.approx(2.5e-5, rel=1e-3)
    assert r["halves_error"] < 1e-8
    assert r["rms_about_line"] < 1e-7


def test_a_change_that_differs_between_halves_shows_in_the_error():
    t = np.linspace(0.0, 30.0, 3001)
    rate = np.where(t < 17.5, 1e-5, 4e-5)
    dz = np.concatenate([[0.0], np.cumsum(rate[1:] * np.diff(t))])
    r = pd.paired_change(t, np.zeros_like(t), t, dz, (5.0, 30.0))
    assert r["first_half"] == pytest.approx(1e-5, rel=1e-3)
    assert r["second_half"] == pytest.approx(4e-5, rel=1e-3)
    assert r["halves_error"] == pytest.approx(1.5e-5, rel=1e-3)
    assert 1e-5 < r["change"] < 4e-5


def test_uncovered_window_is_refused():
    t = np.linspace(0.0, 20.0, 201)
    with pytest.raises(ValueError, match="not covered"):
        pd.paired_change(t, t, t, t, (5.0, 30.0))
