"""scripts/performance_table.py on a synthetic benchmark report: hours per realisation from the
step time and dt, the floor scaled by the stage count, medians chosen over the other aggregates,
mixed and isotropic-mesh rows without a floor."""
import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import performance_table as pt  # noqa: E402


def row(name, ms, aggregate="median", **counters):
    return dict(name=f"{name}_{aggregate}", run_name=name, run_type="aggregate",
                aggregate_name=aggregate, real_time=ms * 1e3, time_unit="us", **counters)


def report():
    level = "level:5/threads:0/real_time"
    return {"context": {"num_cpus": 2, "capsflow_version": "0.1.0 (abc)"}, "benchmarks": [
        row(f"IntegratorStepRk2/{level}", 200.0, dt=1e-4, stages=2),
        row(f"IntegratorStepRk2/{level}", 999.0, aggregate="mean", dt=1e-4, stages=2),
        row(f"IntegratorStepRkc/{level}", 400.0, dt=5e-4, stages=4),
        row(f"IntegratorStepRk2Mixed/{level}", 150.0, dt=1e-4, stages=2),
        row(f"IntegratorStepRkcMixed/{level}", 300.0, dt=5e-4, stages=4),
        row(f"IntegratorStepRk2Isotropic/{level}", 100.0, dt=2.5e-4, stages=2),
        row(f"IntegratorStepRkcIsotropic/{level}", 150.0, dt=5e-4, stages=3),
        row(f"MembraneSelf/{level}", 60.0, step_floor_ms=36.0),
    ]}


def test_hours_floor_and_ratio():
    lines = pt.table(report()).splitlines()
    double = next(line for line in lines if line.startswith("| 5 | icosphere | double"))
    cells = [c.strip() for c in double.strip("|").split("|")][1:]  # without the mesh column
    # rk2: 200 ms x 5e5 steps = 27.8 h; rkc: 400 ms x 1e5 steps = 11.1 h; ratio 0.4.
    assert float(cells[4]) == pytest.approx(200e-3 * 5e5 / 3600, rel=1e-2)
    assert float(cells[8]) == pytest.approx(400e-3 * 1e5 / 3600, rel=1e-2)
    assert float(cells[10]) == pytest.approx(0.4, abs=0.005)
    # Floors: 36 ms per two stages; rkc's four stages are 72 ms per step.
    assert float(cells[5]) == pytest.approx(36e-3 * 5e5 / 3600, rel=1e-2)
    assert float(cells[9]) == pytest.approx(72e-3 * 1e5 / 3600, rel=1e-2)
    mixed = next(line for line in lines if line.startswith("| 5 | icosphere | mixed"))
    assert [c.strip() for c in mixed.strip("|").split("|")][6] == "-"
    # The isotropic mesh: 100 ms x 2e5 steps = 5.6 h, rkc 150 ms x 1e5 steps = 4.2 h, no floor.
    isotropic = next(line for line in lines if line.startswith("| 5 | isotropic | double"))
    cells = [c.strip() for c in isotropic.strip("|").split("|")]
    assert float(cells[5]) == pytest.approx(100e-3 * 2e5 / 3600, rel=1e-2)
    assert float(cells[9]) == pytest.approx(150e-3 * 1e5 / 3600, rel=1e-2)
    assert cells[6] == "-" and cells[10] == "-"
    assert not any(line.startswith("| 5 | isotropic | mixed") for line in lines)
    assert "capsflow 0.1.0 (abc)" in lines[0]
