"""docs/notes/mesh-convergence/slow_variables.py (docs/notes/mesh-convergence.md): on a short run along the long axis
its clearance and sphere-turn statistics are the trajectory's, the snapshot fallback for folders
without the clearance column reproduces that column at the snapshots' times, and u_z is the
least-squares slope; the membrane's turn about the axis recovers a known rotation and is zero
where the forcing keeps the y-mirror symmetry."""
import csv
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

import capsflow

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "docs" / "notes" / "mesh-convergence"))
import slow_variables as sv  # noqa: E402


@pytest.fixture(scope="module")
def axial_run(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("slow") / "run"
    overrides = ["mesh.membrane_level=1", "mesh.sphere_level=0", "time.dt=1e-3", "time.t_end=0.4",
                 "capsule.axis=x", "forcing.type=sinusoidal", "forcing.amplitude=[10,0,0]",
                 "forcing.period=0.2", "output.trajectory_every=10", "output.snapshot_every=50",
                 "output.fit_window=[0,0.4]", "run.start=reference"]  # the held rest state is twisted
    command = [cli, "run", "--out", str(out), "--quiet"]
    for o in overrides:
        command += ["--set", o]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, timeout=120)
    return out


def test_statistics_are_the_trajectorys(axial_run):
    r = sv.slow_variables(capsflow, str(axial_run), (0.1, 0.4))
    t = capsflow.read_trajectory(axial_run / "trajectory.csv")
    inside = (t["t"] >= 0.1) & (t["t"] <= 0.4)
    assert r["rows"] == inside.sum() == 31
    assert r["clearance"]["mean"] == pytest.approx(t["clearance"][inside].mean(), rel=1e-14)
    assert 0.0 < r["clearance"]["min"] < r["clearance"]["mean"] < 0.5
    turn = np.degrees(t["sphere_turn_y"][inside])
    assert r["turn_y_degrees"]["std"] == pytest.approx(turn.std(), rel=1e-14)
    assert r["turn_y_degrees"]["mean_abs"] > 0.1  # the forcing along the axis pitches the sphere
    assert abs(r["turn_x_degrees"]["mean_abs"]) < 1e-9  # and keeps the y-mirror symmetry
    assert r["u_z"] == pytest.approx(np.polyfit(t["t"][inside], t["zc"][inside], 1)[0], rel=1e-12)


def test_snapshot_fallback_reproduces_the_clearance_column(axial_run, tmp_path):
    old = tmp_path / "old"
    shutil.copytree(axial_run, old)
    # A file as runs wrote it before these columns: no provenance line (format 1) either.
    with open(axial_run / "trajectory.csv") as f:
        rows = [row for row in csv.reader(f) if not row[0].startswith("#")]
    keep = [i for i, name in enumerate(rows[0]) if name != "clearance" and not name.startswith("sphere_turn")]
    with open(old / "trajectory.csv", "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows([[row[i] for i in keep] for row in rows])
    table = capsflow.read_trajectory(old / "trajectory.csv")
    assert "clearance" not in table
    times, values = sv.clearance_series(capsflow, str(old), table)
    column = capsflow.read_trajectory(axial_run / "trajectory.csv")
    np.testing.assert_allclose(times, np.arange(9) * 0.05, rtol=0, atol=1e-15)
    expected = np.interp(times, column["t"], column["clearance"])  # the snapshots' times are rows
    np.testing.assert_allclose(values, expected, rtol=0, atol=1e-12)
    assert "turn_y_degrees" not in sv.slow_variables(capsflow, str(old), (0.1, 0.4))


def test_membrane_turn_recovers_a_rotation_about_the_axis():
    nodes = np.asarray(capsflow.prolate_spheroid(2, 3.0, "x").nodes).T + np.array([0.3, -0.2, 0.1])
    angle = np.radians(7.5)
    rotation = np.array([[1, 0, 0], [0, np.cos(angle), -np.sin(angle)], [0, np.sin(angle), np.cos(angle)]])
    centre = nodes.mean(axis=0)
    turned = (nodes - centre) @ rotation.T + centre + np.array([0.05, 0.0, -0.02])  # turned and moved
    assert sv.turn_about_axis(nodes, turned, "x") == pytest.approx(angle, rel=1e-12)
    assert sv.turn_about_axis(turned, nodes, "x") == pytest.approx(-angle, rel=1e-12)


def test_axial_forcing_does_not_turn_the_membrane_about_its_axis(axial_run):
    r = sv.slow_variables(capsflow, str(axial_run), (0.1, 0.4))
    assert r["membrane_turn_degrees"]["samples"] == 7  # snapshots at 0.1, 0.15, ..., 0.4
    assert abs(r["membrane_turn_degrees"]["mean"]) < 1e-9
