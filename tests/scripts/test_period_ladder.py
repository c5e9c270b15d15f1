"""scripts/period_ladder.py: per-period displacements picked from a trajectory at t = kT, and the
per-period order and limit of a synthetic ladder d_h = d0 + c h^p."""
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import period_ladder as pl  # noqa: E402


def test_displacements_per_period_from_a_sampled_trajectory():
    t = np.arange(0.0, 3.0 + 1e-12, 0.05) + 2.0  # starts at t = 2, as a resumed run may
    z = -1e-3 * (t - 2.0) + 1e-2 * np.sin(2 * np.pi * (t - 2.0))  # the oscillation cancels per period
    d = pl.period_displacements({"t": t, "zc": z}, 1.0)
    assert d == pytest.approx([-1e-3] * 3, abs=1e-12)


def test_a_trajectory_shorter_than_a_period_is_an_error():
    t = np.linspace(0.0, 0.5, 11)
    with pytest.raises(ValueError, match="whole period"):
        pl.period_displacements({"t": t, "zc": t}, 1.0)


def test_order_and_limit_per_period():
    d0 = np.array([-4e-3, -3e-3])
    levels = [d0 - 2e-3 * h ** 1.5 for h in (1.0, 0.5, 0.25)]
    r = pl.ladder(levels, ["2", "3", "4"])
    assert r["observed_order"] == pytest.approx([1.5, 1.5], rel=1e-9)
    assert r["richardson_limit"] == pytest.approx(d0.tolist(), rel=1e-9)
    assert r["ratios"][0]["per_period"][0] == pytest.approx(levels[1][0] / levels[0][0], rel=1e-12)


def test_a_ladder_that_does_not_shrink_gives_no_order():
    r = pl.ladder([np.array([1.0]), np.array([2.0]), np.array([4.0])], ["a", "b", "c"])
    assert r["observed_order"] == [None] and r["richardson_limit"] == [None]
