#!/usr/bin/python3
"""Pinned physics: observables of the current code against tests/data/pinned_physics.json, each
with a line saying how it was obtained and a tolerance. Independent values (the Oberbeck /
Chwang & Wu drag of a prolate spheroid) are compared at the discretisation's accuracy; values
produced by a named commit (a short level-2 trajectory, the sag of the settled capsule at levels
2 and 3, the membrane velocity field of a fixed state) at 1e-10 relative, so the test fails when a
physics default changes (a constant, a key's default, a discretisation rule).

  pinned_physics_test.py CAPSFLOW [--update]
--update recomputes the values produced by this commit and rewrites the file (tests/data/README.md:
only on purpose, with a CHANGELOG.md entry saying why). The membrane-velocity and drag entries
need the Python module (PYTHONPATH=BUILD/python) and are skipped without it."""
import argparse
import csv
import json
import math
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "pinned_physics.json"


def last_row(run_dir):
    with open(run_dir / "trajectory.csv") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {k: float(v) for k, v in rows[-1].items()}


def run(capsflow, config, out, overrides):
    command = [capsflow, "run", str(ROOT / config), "--out", str(out), "--quiet"]
    for o in overrides:
        command += ["--set", o]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return last_row(out)


def small_trajectory(capsflow, work):
    row = run(capsflow, "examples/small.toml", work / "small",
              ["time.t_end=0.04", "output.snapshot_every=0", "output.fit_window=[0.0,0.04]"])
    return {k: row[k] for k in ("step", "zc", "xr", "volume", "taylor")}


def settled_sag(level, sphere_level, dt, t_end):
    def compute(capsflow, work):
        row = run(capsflow, "examples/fig2a_az0.toml", work / f"settle{level}",
                  [f"mesh.membrane_level={level}", f"mesh.sphere_level={sphere_level}", f"time.dt={dt}",
                   f"time.t_end={t_end}", 'forcing.type="none"', "solver.volume_correction=true",
                   'solver.sphere_geometry="flat"', 'run.start="reference"', "output.snapshot_every=0",
                   "output.trajectory_every=100", f"output.fit_window=[{t_end / 2},{t_end}]"])
        return {"step": row["step"], "sag": row["zc"] - row["zr"], "taylor": row["taylor"]}
    return compute


def membrane_velocity(capsflow, work):
    import numpy as np
    import capsflow as cf

    config = cf.Config("", ["mesh.membrane_level=2", "mesh.sphere_level=1", "capsule.axis=\"x\""])
    model = cf.CapsuleModel(config)
    y = np.array(model.initial_state(), dtype=float)
    nodes = model.membrane_nodes(y)
    # A fixed, smooth, volume-changing deformation of the reference shape and a displaced sphere.
    x, yy, z = nodes
    deformed = np.array([x * 1.05 + 0.02 * z, yy * 0.97, z / 1.02 + 0.03 * x * x])
    state = model.pack_state(deformed, (0.02, -0.01, -0.05), (1.0, 0.0, 0.0, 0.0))
    v = np.asarray(model.evaluate(state, (1.0, 0.5, -1.0)))
    membrane = v[:3 * model.node_count]
    return {"node_count": float(model.node_count), "norm": float(np.linalg.norm(membrane)),
            "sum": float(membrane.sum()), "first": float(membrane[0]), "last_membrane": float(membrane[-1]),
            "sphere_velocity_z": float(v[3 * model.node_count + 2])}


def spheroid_drag(capsflow, work):
    import capsflow as cf

    body = cf.RigidBody(cf.prolate_spheroid(3, 3.0, "z"), (0.0, 0.0, 0.0))
    r = body.resistance_matrix
    return {"axial": float(r[2][2]), "transverse": float(0.5 * (r[0][0] + r[1][1]))}


COMPUTE = {
    "small_trajectory_200_steps": small_trajectory,
    "settled_sag_level2": settled_sag(2, 1, 1e-2, 40),
    "settled_sag_level3": settled_sag(3, 2, 5e-3, 20),
    "membrane_velocity_level2": membrane_velocity,
    "spheroid_drag_level3": spheroid_drag,
}


def have_module():
    try:
        import capsflow  # noqa: F401
        return True
    except ImportError:
        return False


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("capsflow")
    p.add_argument("--update", action="store_true")
    args = p.parse_args()
    data = json.loads(DATA.read_text())
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, entry in data["observables"].items():
            if entry.get("needs_module") and not have_module():
                print(f"skipped {name}: no capsflow Python module")
                continue
            got = COMPUTE[name](args.capsflow, pathlib.Path(tmp))
            if args.update and entry["source"] == "commit":
                entry["values"] = got
                continue
            for key, expected in entry["values"].items():
                ok = math.isclose(got[key], expected, rel_tol=entry["rel_tol"], abs_tol=entry.get("abs_tol", 0.0))
                print(f"{'ok  ' if ok else 'FAIL'} {name}.{key}: {got[key]!r} (pinned {expected!r}, rel_tol {entry['rel_tol']})")
                if not ok:
                    failures.append(f"{name}.{key}")
    if args.update:
        DATA.write_text(json.dumps(data, indent=1) + "\n")
        print(f"updated {DATA}: say why in CHANGELOG.md")
        return
    if failures:
        sys.exit("pinned physics changed: " + ", ".join(failures) +
                 " (a deliberate change: tests/data/README.md)")
    print("PASS: pinned physics unchanged")


if __name__ == "__main__":
    main()
