"""scripts/pitch_stiffness.py (docs/reproduction.md, stop 24): the untwisted rest state is
unstable to the sphere's pitch once the membrane relaxes around it, while the springs alone
(membrane frozen) restore it; and the script's turn is the rotation it says."""
import pathlib
import sys

import numpy as np
import pytest

import capsflow

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import pitch_stiffness as ps  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[2]


def test_turn_composes_a_rotation_about_the_axis():
    y = np.zeros(10)
    y[-4:] = [np.cos(0.2), 0.0, 0.0, np.sin(0.2)]  # 0.4 rad about e_z
    out = ps.turned(y, 1, 0.3)
    w, x, yq, z = out[-4:]
    # exp(0.3 e_y) exp(0.4 e_z): unit, angle from w, and back again with the inverse turn
    assert np.hypot(np.hypot(w, x), np.hypot(yq, z)) == pytest.approx(1.0, abs=1e-15)
    assert w == pytest.approx(np.cos(0.15) * np.cos(0.2), abs=1e-15)
    np.testing.assert_allclose(ps.turned(out, 1, -0.3)[-4:], y[-4:], atol=1e-15)


def test_the_untwisted_state_is_unstable_to_the_spheres_pitch():
    # Measured (fig2a_az0.toml, flat sphere level 1, axis x, level 1): frozen +1.062 about e_y,
    # relaxed -0.0977, 6.0e-5 below the symmetric state; the ladder over levels 1-5 is -0.098,
    # -0.176, -0.229, -0.235, -0.234 (converged from level 3 on).
    r = ps.level_stiffness(capsflow, str(REPO / "examples" / "fig2a_az0.toml"), 1,
                           ["solver.sphere_geometry=flat", "capsule.axis=x"], 1, 2.0)
    assert r["frozen"][1] == pytest.approx(1.0624, rel=1e-3)
    assert r["relaxed"] == pytest.approx(-0.0977, rel=1e-2)
    assert r["energy_drop"] < 0.0
    assert r["sag"] == pytest.approx(-0.1400, abs=1e-4)
