"""Rest states by energy minimisation (capsflow.rest_state): the state found is at rest in the
dynamics (zero velocity, not merely small energy gradient), keeps the symmetry it was asked to
keep, starts a run that stays put, and, with the membrane or also the sphere free to turn, lies
below the untwisted state in energy (the twist of docs/notes/rest-states-and-twist.md)."""
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import capsflow
from capsflow import rest_states

REPO = pathlib.Path(__file__).resolve().parents[2]
HORIZONTAL = ["capsule.axis=x", "solver.sphere_geometry=flat", "forcing.type=none", "mesh.sphere_level=0"]


def config(level):
    return capsflow.Config("", HORIZONTAL + [f"mesh.membrane_level={level}"])


def max_speed(model, y):
    rate = model.evaluate(y, (0.0, 0.0, -1.0))
    return np.abs(rate[:3 * model.node_count]).max(), np.linalg.norm(rate[3 * model.node_count:3 * model.node_count + 3])


@pytest.fixture(scope="module")
def level1():
    c = config(1)
    return c, capsflow.CapsuleModel(c), capsflow.rest_state(c, tolerance=1e-7)


def test_symmetric_rest_state_is_at_rest(level1):
    c, model, state = level1
    # The reference capsule under gravity moves at O(1e-1); at the rest state the velocities are
    # of the force residual's order (1e-7 of the load), measured 7e-9.
    reference_speed, _ = max_speed(model, model.initial_state())
    membrane, sphere = max_speed(model, state["y"])
    assert reference_speed > 1e-2
    assert membrane < 1e-5 * reference_speed and sphere < 1e-5 * reference_speed, (membrane, sphere)
    assert state["residual"] < 1e-5
    # Symmetric under x -> -x and y -> -y: no sideways offset, the sphere unturned, a real sag.
    assert abs(state["offset"][0]) < 1e-12 and abs(state["offset"][1]) < 1e-12
    assert state["sphere_rotation_degrees"] < 1e-9
    assert -0.3 < state["offset"][2] < -0.1
    assert abs(capsflow.CapsuleModel(c).membrane_surface(state["y"]).volume() - model.reference_volume) < 1e-12


def test_twisted_states_lie_below_the_symmetric_one():
    c = config(2)
    model = capsflow.CapsuleModel(c)
    symmetric = capsflow.rest_state(c, tolerance=1e-7)
    held = capsflow.rest_state(c, mode="held", tolerance=1e-7)
    # The free mode's co-rotation is nearly flat, so the energy line search stops on round-off at
    # a residual of 0.5-2e-6 (measured; it depends on how U's terms are summed): ask for 1e-6.
    free = capsflow.rest_state(c, mode="free", tolerance=1e-6)
    # Measured at level 2: U = -0.37232 (symmetric), -0.37822 (membrane turned 13.7 degrees about
    # the held sphere), -0.39786 (free: sphere turned 95 degrees).
    assert held["energy"] < symmetric["energy"] - 4e-3
    assert free["energy"] < held["energy"] - 1e-2
    assert held["sphere_rotation_degrees"] == 0.0 and free["sphere_rotation_degrees"] > 45.0
    assert held["offset"][2] < symmetric["offset"][2] - 3e-3  # the twisted capsule sags further
    membrane, sphere = max_speed(model, free["y"])
    assert membrane < 1e-6 and sphere < 1e-6, (membrane, sphere)
    assert np.linalg.norm(free["sphere_torque"]) < 1e-7


def test_written_state_starts_a_run_that_stays_put(level1, tmp_path):
    c, _, state = level1
    path = tmp_path / "rest.h5"
    capsflow.write_initial_state(str(path), c, state["y"])
    run_config = c.with_overrides([f"run.initial_state={str(path)!r}".replace("'", '"'), "time.dt=5e-4",
                                   "time.t_end=0.05", "output.trajectory_every=10", "output.snapshot_every=0",
                                   "output.fit_window=[0.0,0.05]"])
    capsflow.run(run_config, tmp_path / "run")
    trajectory = capsflow.read_trajectory(str(tmp_path / "run" / "trajectory.csv"))
    zc = np.asarray(trajectory["zc"])
    assert np.abs(zc - zc[0]).max() < 1e-8
    # Another capsule (a different spring band) refuses the file, naming the difference.
    other = c.with_overrides(["capsule.spring_band=0.4", f"run.initial_state={str(path)!r}".replace("'", '"')])
    with pytest.raises(capsflow.ConfigError, match="spring_band"):
        capsflow.run(other, tmp_path / "other")


def test_left_jacobian_maps_a_rotation_vector_step_to_a_space_rotation():
    w = np.array([0.4, -1.1, 0.7])
    d = 1e-6 * np.array([0.3, 0.5, -0.2])
    step = rest_states._rotation_matrix(w + d) @ rest_states._rotation_matrix(w).T
    small = np.array([step[2, 1] - step[1, 2], step[0, 2] - step[2, 0], step[1, 0] - step[0, 1]]) / 2.0
    assert np.allclose(small, rest_states._left_jacobian(w) @ d, rtol=0, atol=1e-12)


def test_turn_sphere_composes_a_space_rotation():
    y = np.zeros(10)
    y[-4:] = [np.cos(0.2), 0.0, 0.0, np.sin(0.2)]  # 0.4 rad about e_z
    out = capsflow.turn_sphere(y, [0.0, 0.3, 0.0])
    # The quaternion product exp(0.3 e_y) exp(0.4 e_z), written out.
    c1, s1, c2, s2 = np.cos(0.15), np.sin(0.15), np.cos(0.2), np.sin(0.2)
    np.testing.assert_allclose(out[-4:], [c1 * c2, s1 * s2, s1 * c2, c1 * s2], atol=1e-15)
    np.testing.assert_array_equal(out[:-4], y[:-4])
    np.testing.assert_allclose(capsflow.turn_sphere(out, [0.0, -0.3, 0.0])[-4:], y[-4:], atol=1e-15)


def test_bad_arguments_are_refused():
    c = config(1)
    with pytest.raises(ValueError, match="twist_degrees needs mode"):
        capsflow.rest_state(c, twist_degrees=3.0)
    with pytest.raises(ValueError, match="mode must be"):
        capsflow.rest_state(c, mode="twisted")
    with pytest.raises(ValueError, match="b along a coordinate axis"):
        capsflow.rest_state(c, b=(0.3, 0.0, -1.0))
    with pytest.raises(ValueError, match="no rest state"):
        capsflow.rest_state(c.with_overrides(["capsule.sphere=false"]))
    with pytest.raises(ValueError, match="no load"):
        capsflow.rest_state(c, mode="free", b=(0.0, 0.0, 0.0))


def test_script_writes_the_state_and_reports_it(tmp_path):
    toml = tmp_path / "c.toml"
    toml.write_text(config(1).to_toml())
    out = tmp_path / "s.h5"
    done = subprocess.run([sys.executable, str(REPO / "scripts" / "rest_state.py"), str(toml), "--out", str(out),
                           "--check"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "written" in done.stdout and out.exists()
    bad = subprocess.run([sys.executable, str(REPO / "scripts" / "rest_state.py"), str(toml), "--out", str(out),
                          "--set", "mesh.membrane_level=12"], capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and "mesh.membrane_level" in bad.stderr


def test_a_line_search_step_through_an_inverted_surface_is_shortened_not_fatal():
    # A narrow radial ring barely holds the membrane's twist: L-BFGS's trial steps turn the
    # surface inside out. Those steps must be refused as infinitely costly (the search goes on
    # or stops with a RuntimeError naming the residual), never leak a complex volume scale.
    c = capsflow.Config("", ["capsule.axis=x", "mesh.membrane_level=2", "mesh.sphere_level=1",
                             "capsule.spring_band=0.15", "forcing.type=none"])
    try:
        state = capsflow.rest_state(c, mode="held")
    except RuntimeError as e:
        assert "residual" in str(e)
    else:
        assert state["residual"] < 1e-4


def test_cpp_held_rest_state_agrees_with_scipy():
    # model/rest_state.hpp (LBFGSpp), the settled start's solver, against mode "held" here.
    c = config(2)
    model = capsflow.CapsuleModel(c)
    ours = model.held_rest_state(tolerance=1e-7)
    theirs = capsflow.rest_state(c, mode="held", tolerance=1e-7)
    assert ours["residual"] < 1e-6
    assert abs(ours["energy"] - theirs["energy"]) < 1e-10
    np.testing.assert_allclose(ours["offset"], theirs["offset"], rtol=0, atol=1e-6)
    np.testing.assert_array_equal(ours["y"][-4:], model.initial_state()[-4:])
    with pytest.raises(ValueError, match="no rest state"):
        capsflow.CapsuleModel(c.with_overrides(["capsule.sphere=false"])).held_rest_state()
