"""Mesh continuation (capsflow.prolong_state, scripts/prolong_state.py): the reference shape of
level L carried to L + 1 approaches level L + 1's own reference shape at second order (the chords'
midpoints lie h^2 / (8 R) inside the surface), a rigid motion of the state commutes with the
prolongation, the volume is the fine mesh's V0, and wrong pairs of configurations are refused."""
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import capsflow

REPO = pathlib.Path(__file__).resolve().parents[2]
HORIZONTAL = ["capsule.axis=x", "solver.sphere_geometry=flat", "forcing.type=none", "mesh.sphere_level=0"]


def config(level, extra=()):
    return capsflow.Config("", HORIZONTAL + [f"mesh.membrane_level={level}"] + list(extra))


def membrane(model, y):
    return y[:3 * model.node_count].reshape(model.node_count, 3).T


def test_prolonged_reference_shape_converges_at_second_order():
    gaps = []
    for level in (1, 2, 3):
        coarse, fine = config(level), config(level + 1)
        y = capsflow.prolong_state(coarse, capsflow.CapsuleModel(coarse).initial_state(), fine)
        fine_model = capsflow.CapsuleModel(fine)
        reference = fine_model.initial_state()
        assert y.shape == reference.shape
        np.testing.assert_array_equal(y[3 * fine_model.node_count:], reference[3 * fine_model.node_count:])
        assert fine_model.membrane_surface(y).volume() == pytest.approx(fine_model.reference_volume, rel=1e-12)
        gaps.append(np.abs(membrane(fine_model, y) - membrane(fine_model, reference)).max())
    orders = np.log2(np.array(gaps[:-1]) / np.array(gaps[1:]))
    # measured: gaps 7.1e-2, 1.8e-2, 4.5e-3 (orders 1.99, 2.00; level 4 -> 5: 1.1e-3)
    assert gaps[-1] < 6e-3
    assert np.all(orders > 1.9) and np.all(orders < 2.1), (gaps, orders)


def test_a_rigid_motion_commutes_with_the_prolongation():
    coarse, fine = config(2), config(3)
    model, fine_model = capsflow.CapsuleModel(coarse), capsflow.CapsuleModel(fine)
    y = model.initial_state()
    angle = 0.3
    rotation = np.array([[np.cos(angle), -np.sin(angle), 0.0], [np.sin(angle), np.cos(angle), 0.0], [0.0, 0.0, 1.0]])
    shift = np.array([0.1, -0.2, 0.05])
    moved = y.copy()
    moved[:3 * model.node_count] = (rotation @ membrane(model, y) + shift[:, None]).T.ravel()
    a = membrane(fine_model, capsflow.prolong_state(coarse, y, fine))
    b = membrane(fine_model, capsflow.prolong_state(coarse, moved, fine))
    np.testing.assert_allclose(b, rotation @ a + shift[:, None], atol=1e-13)


def test_refuses_other_capsules_levels_and_sizes():
    coarse = config(1)
    y = capsflow.CapsuleModel(coarse).initial_state()
    with pytest.raises(ValueError, match="membrane_level"):
        capsflow.prolong_state(coarse, y, config(3))
    with pytest.raises(ValueError, match="capsule"):
        capsflow.prolong_state(coarse, y, config(2, ["capsule.aspect_ratio=2.0"]))
    with pytest.raises(ValueError, match="entries"):
        capsflow.prolong_state(coarse, y[:-1], config(2))


def test_script_writes_a_state_a_finer_run_accepts(tmp_path):
    coarse = config(1)
    coarse_file = tmp_path / "coarse.h5"
    capsflow.write_initial_state(str(coarse_file), coarse, capsflow.CapsuleModel(coarse).initial_state())
    fine_file = tmp_path / "fine.h5"
    done = subprocess.run([sys.executable, str(REPO / "scripts" / "prolong_state.py"), str(coarse_file),
                           "--out", str(fine_file), "--set", "mesh.sphere_level=1"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "level 1 -> 2: 42 -> 162 nodes" in done.stdout
    fine = config(2, ["mesh.sphere_level=1"])
    run = capsflow.run(fine.with_overrides([f'run.initial_state="{fine_file}"', "time.t_end=0.002", "time.dt=1e-3",
                                            "output.trajectory_every=1", "output.snapshot_every=0"]),
                       tmp_path / "run")
    assert run["steps"] == 2
    saved_config, saved_y = capsflow.read_state(fine_file)
    assert saved_config.to_toml() == fine.to_toml() and saved_y.shape == (3 * 162 + 7,)
    coarse_again, y_again = capsflow.read_state(coarse_file)
    np.testing.assert_array_equal(y_again, capsflow.CapsuleModel(coarse).initial_state())
    with pytest.raises(RuntimeError):
        capsflow.read_state(tmp_path / "missing.h5")
    missing = subprocess.run([sys.executable, str(REPO / "scripts" / "prolong_state.py"), str(tmp_path / "missing.h5"),
                              "--out", str(tmp_path / "y.h5")], capture_output=True, text=True, timeout=120)
    assert missing.returncode == 2 and "missing.h5" in missing.stderr
    bad = subprocess.run([sys.executable, str(REPO / "scripts" / "prolong_state.py"), str(coarse_file),
                          "--out", str(tmp_path / "x.h5"), "--set", "capsule.aspect_ratio=2.0"],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and "capsule" in bad.stderr
