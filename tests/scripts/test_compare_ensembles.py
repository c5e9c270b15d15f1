"""scripts/compare_ensembles.py's paired statistics against a hand-computed case: the common
noise cancels in the differences, so their standard error is far below the means'."""
import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import compare_ensembles as ce  # noqa: E402


def rows(values):
    return {f"realization_000{k}": {"velocity": [0.0, 1.0, v]} for k, v in enumerate(values)}


def test_paired_difference_removes_the_common_noise():
    noise = [0.3, -0.1, 0.2, -0.4]
    first = rows([-1.0 + n for n in noise])
    second = rows([-0.5 + n + d for n, d in zip(noise, [0.01, -0.01, 0.01, -0.01])])
    second["realization_0009"] = {"velocity": [0.0, 0.0, 100.0]}  # no partner: ignored
    z = ce.compare(first, second)["components"]["u_z"]
    assert z["first_mean"] == pytest.approx(-1.0)
    assert z["second_mean"] == pytest.approx(-0.5)
    assert z["paired_difference"] == pytest.approx(0.5)
    # differences 0.51, 0.49, 0.51, 0.49: sample sd 0.011547, standard error 0.005774
    assert z["paired_difference_standard_error"] == pytest.approx(0.01 / 3 ** 0.5, rel=1e-9)
    # the means' own errors carry the noise: sd of (0.3, -0.1, 0.2, -0.4) is sqrt(0.3 / 3), over 2
    assert z["first_standard_error"] == pytest.approx(0.1 ** 0.5 / 2, rel=1e-12)
    assert z["ratio_of_means"] == pytest.approx(0.5)
    assert z["max_abs_difference"] == pytest.approx(0.51)
    assert ce.compare(first, second)["realizations"] == 4
    assert ce.compare(first, second)["components"]["u_y"]["ratio_of_means"] == pytest.approx(1.0)


def test_needs_two_common_realisations():
    with pytest.raises(ValueError, match="fewer than 2"):
        ce.compare(rows([1.0]), rows([2.0, 3.0]))
