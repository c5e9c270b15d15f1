"""scripts/mesh_ladder.py on a synthetic ladder u_h = u0 + c h^p with a per-realisation noise
shared by every level: the paired differences, the observed order and the limit come back."""
import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import mesh_ladder as ml  # noqa: E402


def level(h, noise, u0=-1e-4, c=-2e-4, p=1.5):
    return {f"realization_000{k}": {"velocity": [0.0, 0.0, u0 + c * h ** p + n]} for k, n in enumerate(noise)}


def test_order_and_limit_of_a_known_ladder():
    noise = [3e-5, -2e-5, 1e-5]
    levels = [level(h, noise) for h in (1.0, 0.5, 0.25)]
    levels[0]["realization_0007"] = {"velocity": [0.0, 0.0, 1.0]}  # not at every level: ignored
    r = ml.ladder(levels, ["2", "3", "4"])
    assert r["realizations"] == ["realization_0000", "realization_0001", "realization_0002"]
    assert r["observed_order"] == pytest.approx(1.5, rel=1e-9)
    assert r["richardson_limit"] == pytest.approx(-1e-4 + sum(noise) / 3, rel=1e-9)
    # the shared noise cancels in the differences: their standard error is round-off
    assert r["differences"][0]["mean"] == pytest.approx(-2e-4 * (0.5 ** 1.5 - 1.0), rel=1e-9)
    assert r["differences"][0]["standard_error"] < 1e-15
    assert r["levels"][0]["standard_error"] == pytest.approx(1.4529663145135578e-05, rel=1e-6)


def test_a_non_monotone_ladder_gives_no_order():
    levels = [level(h, [0.0, 1e-6]) for h in (1.0, 0.5)] + [level(1.0, [0.0, 1e-6])]
    r = ml.ladder(levels, ["a", "b", "c"])
    assert r["observed_order"] is None and r["richardson_limit"] is None


def test_needs_a_common_realisation():
    with pytest.raises(ValueError, match="no realisation"):
        ml.ladder([level(1.0, [0.0]), {}], ["a", "b"])
