#!/usr/bin/python3
"""Fig. 2c's frozen-shape velocity (MODEL.md §5) split by the part of the torque that drives it.
The torque T = V0 d x b, d = x_r - r_c, b = alpha + g/|g|, has a forcing part V0 d x alpha and a
gravity part V0 d x (0, 0, -1); the mobility problem is linear in T, so V_z is their sum. For each
membrane snapshot of a sinusoidal run in [T0, T1] this solves the frozen-shape mobility problem
for each part (the Python binding's RigidBody; the run's own solver options are not read: the
binding's defaults, flat elements) and prints d, alpha, both V_z and their sum, which is the run's
rigid_vz.csv where it sampled the same step.

Usage: PYTHONPATH=build/python scripts/rigid_torque_split.py RUN [--from T0] [--to T1]"""
import argparse
import math
import pathlib
import sys

import h5py
import numpy as np

sys.path.append(str(pathlib.Path(__file__).resolve().parent.parent / "python"))  # capsflow_plots
import capsflow  # noqa: E402
from capsflow_plots import run_data  # noqa: E402


def membrane(path):
    with h5py.File(path, "r") as f:
        nodes = np.asarray(f["membrane/nodes"], dtype=np.float64)
        triangles = np.asarray(f["membrane/triangles"], dtype=np.int64)
    if nodes.shape[0] != 3:
        nodes, triangles = nodes.T, triangles.T
    return capsflow.SurfaceMesh(np.ascontiguousarray(nodes), np.ascontiguousarray(triangles))


def split(run, t0=0.0, t1=math.inf):
    """One dict per snapshot step in [t0, t1] with t, d (3), alpha (3), vz_forcing, vz_gravity, vz."""
    run = pathlib.Path(run)
    config = run_data.read_config(run)
    forcing = config.get("forcing", {})
    if forcing.get("type") != "sinusoidal":
        raise ValueError(f"{run}: forcing.type is '{forcing.get('type')}', the split needs 'sinusoidal'")
    amplitude, period = np.asarray(forcing["amplitude"], dtype=float), forcing["period"]
    dt = config["time"]["dt"]
    trajectory = run_data.read_trajectory(run)
    snapshots = sorted((run / "snapshots").glob("snapshot_*.h5"))
    if not snapshots:
        raise ValueError(f"{run}: no snapshots (output.snapshot_every = 0)")
    v0 = membrane(snapshots[0]).volume()  # the reference volume the run's sphere weight uses
    rows = []
    for path in snapshots:
        step = int(path.stem.split("_")[1])
        t = step * dt
        row = np.flatnonzero(trajectory["step"] == step)
        if not t0 <= t <= t1 or row.size == 0:
            continue
        mesh = membrane(path)
        rc = np.asarray(mesh.volume_centre())
        d = np.array([trajectory[k][row[0]] for k in ("xr", "yr", "zr")]) - rc
        alpha = amplitude * math.cos(2 * math.pi * t / period)
        body = capsflow.RigidBody(mesh, rc)
        vz = [body.mobility(torque=v0 * np.cross(d, b))["velocity"][2] for b in (alpha, np.array([0.0, 0.0, -1.0]))]
        rows.append({"step": step, "t": t, "d": d, "alpha": alpha, "vz_forcing": vz[0], "vz_gravity": vz[1],
                     "vz": vz[0] + vz[1]})
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run")
    parser.add_argument("--from", dest="t0", type=float, default=0.0)
    parser.add_argument("--to", dest="t1", type=float, default=math.inf)
    args = parser.parse_args()
    try:
        rows = split(args.run, args.t0, args.t1)
    except ValueError as e:
        sys.exit(str(e))
    print("t,d_x,d_z,alpha_x,vz_forcing,vz_gravity,vz")
    for r in rows:
        print(f"{r['t']:.6g},{r['d'][0]:.4g},{r['d'][2]:.4g},{r['alpha'][0]:.4g},{r['vz_forcing']:.4e},"
              f"{r['vz_gravity']:.4e},{r['vz']:.4e}")


if __name__ == "__main__":
    main()
