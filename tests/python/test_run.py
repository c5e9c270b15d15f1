"""Running simulations from Python: the run driver gives the CLI's files bitwise, the callback
fires at the requested steps and can stop a run, the in-memory stepper reproduces the trajectory
rows bitwise, and a body acceleration written in Python drives the same model."""
import filecmp
import math
import os
import subprocess

import numpy as np
import pytest

import capsflow
from conftest import TINY_OVERRIDES


@pytest.fixture(scope="module")
def tiny_file(tmp_path_factory, tiny_config):
    path = tmp_path_factory.mktemp("config") / "tiny.toml"
    path.write_text(tiny_config.to_toml())
    return path


@pytest.fixture(scope="module")
def python_run(tmp_path_factory, tiny_file):
    out = tmp_path_factory.mktemp("python") / "run"
    seen = []
    summary = capsflow.run(tiny_file, out, callback=lambda step, t: seen.append((step, t)), every=10)
    return out, summary, seen


def test_python_and_cli_runs_are_bitwise_identical(cli, tiny_file, python_run, tmp_path):
    out_cli = tmp_path / "cli"
    subprocess.run([cli, "run", str(tiny_file), "--out", str(out_cli), "--quiet"], check=True,
                   stdout=subprocess.DEVNULL, timeout=120)
    out_py = python_run[0]
    for name in ["trajectory.csv", "config.toml"]:
        assert filecmp.cmp(out_cli / name, out_py / name, shallow=False), name
    # A Config built from a dict instead of the file gives the same bytes too.
    sections = {}
    for item in TINY_OVERRIDES:
        key, value = item.split("=", 1)
        section, name = key.split(".")
        sections.setdefault(section, {})[name] = eval(value)
    out_dict = tmp_path / "dict"
    capsflow.run(capsflow.Config.from_dict(sections), out_dict)
    assert filecmp.cmp(out_cli / "trajectory.csv", out_dict / "trajectory.csv", shallow=False)


def test_callback_every_k_steps(python_run, tiny_config):
    _, summary, seen = python_run
    assert [s for s, _ in seen] == [0, 10, 20, 30, 40, 50]
    assert all(t == s * tiny_config.dt for s, t in seen)
    assert summary["steps"] == 50
    with pytest.raises(ValueError, match="multiple"):
        capsflow.run(tiny_config, "unused", every=7)


def test_callback_exception_stops_the_run_and_resume_finishes_it(tiny_config, tmp_path, python_run):
    def stop(step, t):
        if step == 20:
            raise RuntimeError("stop here")

    out = tmp_path / "stopped"
    with pytest.raises(RuntimeError, match="stop here"):
        capsflow.run(tiny_config.with_overrides(["output.checkpoint_every=10"]), out, callback=stop)
    assert (out / "checkpoint.h5").exists()
    capsflow.run(tiny_config.with_overrides(["output.checkpoint_every=10"]), out, resume=True)
    assert filecmp.cmp(out / "trajectory.csv", python_run[0] / "trajectory.csv", shallow=False)


def test_read_run_and_analysis(python_run):
    out, summary, _ = python_run
    data = capsflow.read_run(out)
    t = data.trajectory["t"]
    assert t.dtype == np.float64 and len(t) == 11
    assert data.summary["status"] == "completed"
    assert data.config["mesh"]["membrane_level"] == 1
    assert capsflow.folder_kind(out) == "run"
    u = capsflow.analyze_run(out, 0.0, 0.005)
    np.testing.assert_array_equal(u, summary["migration_velocity"])
    assert data.snapshot_files, "snapshot_every = 25 writes snapshots"
    snap = data.read_snapshot(-1)
    assert "membrane" in snap and "nodes" in snap["membrane"]


def test_stepper_reproduces_the_trajectory_rows_bitwise(tiny_config, python_run):
    table = capsflow.read_trajectory(python_run[0] / "trajectory.csv")
    sim = capsflow.Simulation(tiny_config)
    rows = sim.run(callback=lambda s: s.observables(), every=5)
    assert len(rows) == len(table["t"])
    for i, row in enumerate(rows):
        # trajectory.csv prints 17 significant digits: the doubles round-trip exactly.
        assert row["t"] == table["t"][i]
        np.testing.assert_array_equal(row["volume_centre"], [table["xc"][i], table["yc"][i], table["zc"][i]])
        np.testing.assert_array_equal(row["sphere_centre"], [table["xr"][i], table["yr"][i], table["zr"][i]])
        assert row["volume"] == table["volume"][i] and row["taylor"] == table["taylor"][i]
        assert row["clearance"] == table["clearance"][i]
        assert 0.0 < row["clearance"] < 0.5
        np.testing.assert_array_equal(row["sphere_turn"], [table[f"sphere_turn_{c}"][i] for c in "xyz"])
        np.testing.assert_array_equal(row["alpha"], [table["alpha_x"][i], table["alpha_y"][i], table["alpha_z"][i]])
        np.testing.assert_array_equal(row["major_axis"], [table[f"major_axis_{c}"][i] for c in "xyz"])


def test_stepper_corrects_the_volume_as_the_run_does(tiny_config, tmp_path):
    config = tiny_config.with_overrides(["solver.volume_correction=true", "output.snapshot_every=0"])
    capsflow.run(config, tmp_path / "run")
    table = capsflow.read_trajectory(tmp_path / "run" / "trajectory.csv")
    rows = capsflow.Simulation(config).run(callback=lambda s: s.observables(), every=5)
    assert [r["volume"] for r in rows] == list(table["volume"])
    assert [r["volume_centre"][2] for r in rows] == list(table["zc"])


def test_time_step_stability_matches_the_run_summary(tiny_config, python_run):
    # The same state and body acceleration as the run's check before its first step.
    s = capsflow.Simulation(tiny_config).time_step_stability()
    assert s == python_run[1]["time_step_stability"]
    assert s["integrator_limit"] == 2.0
    assert s["largest_stable_dt"] == pytest.approx(2.0 / s["stiffest_rate"], rel=1e-14)
    assert s["dt_times_rate"] == pytest.approx(tiny_config.dt * s["stiffest_rate"], rel=1e-14)
    assert 0.0 < s["dt_times_rate"] < 2.0


def test_python_acceleration_equals_the_constant_forcing(tiny_config):
    a = (0.7, -0.3, 0.2)
    constant = tiny_config.with_overrides(['forcing.type="constant"', f"forcing.amplitude={list(a)}"])
    reference = capsflow.Simulation(constant)
    reference.advance(20)
    times = []

    def b(t):
        times.append(t)
        return (a[0], a[1], -1.0 + a[2])

    custom = capsflow.Simulation(tiny_config, acceleration=b)
    custom.advance(20)
    np.testing.assert_array_equal(custom.state, reference.state)
    assert len(times) == 40 and times[1] == tiny_config.dt  # Heun: stages at t_n and t_n+1
    with pytest.raises(TypeError):
        capsflow.Simulation(tiny_config, acceleration=3.0)
    broken = capsflow.Simulation(tiny_config, acceleration=lambda t: (1.0, 2.0))
    with pytest.raises(ValueError, match="acceleration"):
        broken.advance(1)


def test_step_mean_forcing_is_what_body_acceleration_stage_gives(tiny_config):
    step_mean = tiny_config.with_overrides(['forcing.within_step="step_mean"'])
    native = capsflow.Simulation(step_mean)
    native.advance(20)
    forcing = capsflow.BodyAcceleration(step_mean)
    calls = []

    def b(t):
        step = len(calls) // 2  # Heun: two stages per step
        calls.append(t)
        return tuple(forcing.stage(step, 0.0 if len(calls) % 2 else 1.0))

    custom = capsflow.Simulation(tiny_config, acceleration=b)
    custom.advance(20)
    np.testing.assert_array_equal(custom.state, native.state)
    interpolated = capsflow.Simulation(tiny_config)
    interpolated.advance(20)
    assert not np.array_equal(interpolated.state, native.state)


def test_model_evaluate_with_runge_kutta_matches_the_stepper(tiny_config):
    # The loop below starts from the reference shape and has no volume correction.
    constant = tiny_config.with_overrides(['forcing.type="constant"', "forcing.amplitude=[0.5,0,0]",
                                           "solver.volume_correction=false", "run.start=reference"])
    sim = capsflow.Simulation(constant)
    sim.advance(3)
    model = capsflow.CapsuleModel(constant)
    rk = capsflow.RungeKutta("rk2", model.state_size)
    y = model.initial_state()
    b = np.array([0.5, 0.0, -1.0])
    for step in range(3):
        y = rk.advance(lambda state, s, f, t: model.evaluate(state, b), step, constant.dt, y)
        q = y[-4:] / np.linalg.norm(y[-4:])
        y = np.concatenate([y[:-4], q])
    np.testing.assert_allclose(y, sim.state, rtol=0, atol=1e-12)  # only q is normalised differently
    assert model.last_evaluation["volume"] > 0
    assert model.membrane_nodes(y).shape == (3, model.node_count)


def test_rigid_capsule_velocity_of_a_symmetric_shape_is_zero(tiny_config):
    # Sphere at the volume centre: no torque, no force, so the frozen capsule does not move.
    model = capsflow.CapsuleModel(tiny_config)
    y = model.initial_state()
    v = capsflow.rigid_capsule_velocity(model.membrane_surface(y), model.sphere_centre(y), model.reference_volume,
                                        (0.0, 0.0, -1.0))
    np.testing.assert_allclose(v["velocity"], 0.0, atol=1e-12)
    assert math.isfinite(v["angular_velocity"][0])
