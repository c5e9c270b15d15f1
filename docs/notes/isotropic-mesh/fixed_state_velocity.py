#!/usr/bin/python3
"""The capsule's velocity at one fixed deformed state on both membrane meshes, levels 2-5.

The state is the stress-free capsule deformed by the analytic field of bench/capsule_step_bench.cpp
(x += 0.03 (sin 3z, 0.2 x, y^2), sphere centre moved by (0.02, -0.01, 0.05)) under the body
acceleration b = (3, -2, 10); the quantities are the sphere's velocity dr_c/dt and the membrane's
area-weighted mean velocity, both of the continuous problem as the mesh is refined. Writes JSON.

  PYTHONPATH=build/python /usr/bin/python3 docs/notes/isotropic-mesh/fixed_state_velocity.py OUT.json
"""
import argparse
import json
import subprocess

import numpy as np

import capsflow as cf


def deformed_state(model):
    y = model.initial_state()
    x = model.membrane_nodes(y)
    x = x + 0.03 * np.stack([np.sin(3 * x[2]), 0.2 * x[0], x[1] ** 2])
    centre = model.sphere_centre(y) + np.array([0.02, -0.01, 0.05])
    return model.pack_state(x, centre, model.orientation(y)), x


def velocity(level, mesh, extra=""):
    """extra: more TOML tables appended to the configuration (e.g. a [solver] table)."""
    config = cf.Config(f'[mesh]\nmembrane_level = {level}\nsphere_level = 2\n'
                       f'membrane_mesh = "{mesh}"\n[run]\nstart = "reference"\n{extra}')
    model = cf.CapsuleModel(config)
    y, x = deformed_state(model)
    dydt = model.evaluate(y, (3.0, -2.0, 10.0))
    n = model.node_count
    u = dydt[:3 * n].reshape(n, 3).T
    surface = model.reference_membrane
    surface.nodes = x
    w = np.array(surface.nodal_areas())
    return {"level": level, "nodes": n,
            "sphere_velocity": dydt[3 * n:3 * n + 3].tolist(),
            "membrane_mean_velocity": (u @ w / w.sum()).tolist()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--levels", type=int, nargs="+", default=[2, 3, 4, 5])
    args = parser.parse_args()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    rows = {mesh: [velocity(level, mesh) for level in args.levels]
            for mesh in ("icosphere", "isotropic")}
    with open(args.out, "w") as f:
        json.dump({"code": commit, "b": [3.0, -2.0, 10.0], "rows": rows}, f, indent=1)
    for mesh, levels in rows.items():
        for r in levels:
            print(mesh, r["level"], r["nodes"], np.round(r["sphere_velocity"], 7),
                  np.round(r["membrane_mean_velocity"], 7))


if __name__ == "__main__":
    main()
