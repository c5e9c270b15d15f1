#!/usr/bin/python3
"""The settled capsule in seconds: the rest state of a configuration's capsule under gravity, by
minimising its potential energy (capsflow.rest_state, python/capsflow/rest_states.py), written as a
file for run.initial_state. Prints the energy, the sphere's offset from the volume centre (its sag),
the sphere's rotation, the relative force residual and, with --check, the largest velocity that
the dynamics gives at the state (zero at a rest state, up to the residual).

Usage: PYTHONPATH=build/python scripts/rest_state.py CONFIG.toml --out STATE.h5 [--set key=value ...]
           [--mode symmetric|held|free] [--twist DEG] [--tolerance TOL] [--check] [--json]
--mode (capsflow.rest_state): symmetric (default) the untwisted state; held the membrane free to
turn about the sphere, whose orientation is held (the twisted state unforced runs settle to); free
the sphere free too (the discrete energy's minimum). --twist: the seed for held and free (default 2
degrees)."""
import argparse
import json
import sys

import numpy as np

import capsflow


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("config")
    parser.add_argument("--out", required=True, help="file for run.initial_state (.h5)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="overrides")
    parser.add_argument("--mode", choices=("symmetric", "held", "free"), default="symmetric")
    parser.add_argument("--twist", type=float, default=None, help="held, free: start the membrane turned by DEG")
    parser.add_argument("--tolerance", type=float, default=1e-5, help="relative force residual (default 1e-5)")
    parser.add_argument("--check", action="store_true", help="evaluate the dynamics at the state")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if not args.out.endswith(".h5"):
        parser.error("--out must name an .h5 file")
    if not (0.0 < args.tolerance < 1.0):
        parser.error(f"--tolerance must be in (0, 1), got {args.tolerance}")
    try:
        config = capsflow.Config.load(args.config, args.overrides)
        state = capsflow.rest_state(config, mode=args.mode, twist_degrees=args.twist, tolerance=args.tolerance)
    except (capsflow.ConfigError, ValueError, RuntimeError) as e:
        print(f"rest_state.py: {e}", file=sys.stderr)
        return 2
    capsflow.write_initial_state(args.out, config, state["y"])
    report = {k: state[k] for k in ("energy", "residual", "sphere_rotation_degrees", "iterations", "message")}
    report["offset"] = [float(v) for v in state["offset"]]
    report["sphere_torque"] = [float(v) for v in state["sphere_torque"]]
    report["out"] = args.out
    if args.check:
        model = capsflow.CapsuleModel(config)
        rate = model.evaluate(state["y"], (0.0, 0.0, -1.0))
        n = model.node_count
        report["max_membrane_speed"] = float(np.abs(rate[:3 * n]).max())
        report["sphere_speed"] = float(np.linalg.norm(rate[3 * n:3 * n + 3]))
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        off = report["offset"]
        print(f"rest state ({args.mode}): U = {report['energy']:.10g}, "
              f"offset x_r - r_c = ({off[0]:.6g}, {off[1]:.6g}, {off[2]:.6g}), sphere turned "
              f"{report['sphere_rotation_degrees']:.2f} deg, residual {report['residual']:.1e}, "
              f"{report['iterations']} iterations, torque on the sphere {np.linalg.norm(report['sphere_torque']):.1e}")
        if args.check:
            print(f"dynamics at the state: max membrane speed {report['max_membrane_speed']:.2e}, "
                  f"sphere speed {report['sphere_speed']:.2e}")
        print(f"written: {args.out} (run.initial_state)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
