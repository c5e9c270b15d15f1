"""scripts/compare_integrators.py on synthetic trajectories: rows are matched at multiples of
0.01 whatever each run's sampling, a known offset of the volume centre and of the Taylor
deformation comes back, and the per-period sinking error is relative to the reference's."""
import argparse
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import compare_integrators as ci  # noqa: E402


def trajectory(dt, rows_every, offset=0.0, sink=-1e-3):
    t = np.arange(0.0, 0.6 + 1e-12, dt * rows_every)
    return {"t": t, "xc": np.zeros_like(t), "yc": 0.01 * np.sin(2 * np.pi * t / 0.3) + offset * t,
            "zc": sink * t / 0.3, "taylor": 0.5 + 0.5 * offset * t}


def test_a_known_difference_comes_back_on_the_shared_rows():
    ref = trajectory(1e-4, 50)  # rows every 5e-3
    run = trajectory(5e-4, 20, offset=1e-6, sink=-1.01e-3)  # every 1e-2
    d = ci.compare(ref, run, 0.3)
    assert d["t_compared"] == pytest.approx(0.6)
    # y differs by 1e-6 t, z by 1e-5 t / 0.3: the distance at t = 0.6
    assert d["dr_c_end"] == pytest.approx(np.hypot(6e-7, 2e-5), rel=1e-6)
    assert d["max_d_taylor"] == pytest.approx(3e-7, rel=1e-6)
    assert d["sinking_error"] == pytest.approx(0.01, rel=1e-6)
    assert len(d["sinking_per_period"]) == 2


def test_runs_without_shared_rows_are_refused():
    ref = {"t": np.array([0.005, 0.015]), "xc": np.zeros(2), "yc": np.zeros(2), "zc": np.zeros(2),
           "taylor": np.zeros(2)}
    with pytest.raises(ValueError, match="fewer than two"):
        ci.compare(ref, ref, 0.3)


def test_run_arguments_name_integrator_and_dt():
    assert ci.parse_run("rkc:5e-4") == ("rkc", 5e-4, "interpolated")
    assert ci.parse_run("rkc:1e-3:step_mean") == ("rkc", 1e-3, "step_mean")
    assert ci.run_name("rkc", 1e-3, "step_mean") == "rkc_0.001_step_mean"
    assert ci.run_name("rk2", 1e-4, "interpolated") == "rk2_0.0001"
    with pytest.raises(argparse.ArgumentTypeError, match="rk2, rk4 or rkc"):
        ci.parse_run("euler:1e-3")
    with pytest.raises(argparse.ArgumentTypeError):
        ci.parse_run("rkc")
    with pytest.raises(argparse.ArgumentTypeError):
        ci.parse_run("rkc:1e-3:midpoint")
