#!/usr/bin/python3
"""Time-step accuracy of integrators on a deterministic capsule run: sinusoidal forcing along y
(A' = 10, T = 0.3) from the settled capsule, one `capsflow run` per INTEGRATOR:DT, each compared
with the reference run on their common trajectory rows (t a multiple of 0.01).

Per run: the stage count (summary.json), capsule evaluations per unit time (stages / dt), the
largest and the final distance of the volume centre from the reference's, the largest difference
of the Taylor deformation, and the largest error of the per-period sinking z_c(kT) - z_c((k-1)T)
relative to the reference's largest one. The reference is the first run; its own time-step error
is what a run at half its dt (given as another run) differs from it by, times 4/3 for a
second-order method.

A run given as INTEGRATOR:DT:step_mean sees the forcing's mean over each step at every stage
(forcing.within_step = "step_mean"); the others see it at the stage's time.

Usage:
  /usr/bin/python3 scripts/compare_integrators.py BUILD OUT --level 5 \\
      rk2:1e-4 rk2:5e-5 rkc:5e-4 rkc:1e-3 rkc:1e-3:step_mean [--t-end 0.6] [--set KEY=VALUE ...]
      [--json]
Runs already finished under OUT are reused (delete a folder to rerun it); runs go one at a time,
each on all cores.
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from period_ladder import period_displacements  # noqa: E402
from trajectory_csv import read_trajectory  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
ROW_SPACING = 0.01  # trajectory rows compared at multiples of this time


def parse_run(text):
    integrator, _, rest = text.partition(":")
    dt, _, within = rest.partition(":")
    if integrator not in ("rk2", "rk4", "rkc") or not dt or within not in ("", "step_mean"):
        raise argparse.ArgumentTypeError(
            f"'{text}': want INTEGRATOR:DT or INTEGRATOR:DT:step_mean with INTEGRATOR rk2, rk4 or rkc")
    return integrator, float(dt), within or "interpolated"


def run_name(integrator, dt, within):
    return f"{integrator}_{dt:g}" + ("_step_mean" if within == "step_mean" else "")


def run_one(build, out, level, integrator, dt, within, t_end, period, sets):
    folder = pathlib.Path(out) / run_name(integrator, dt, within)
    summary = folder / "summary.json"
    if summary.exists() and json.loads(summary.read_text()).get("status") == "completed":
        return folder
    every = max(1, round(ROW_SPACING / dt))
    keys = [f"mesh.membrane_level={level}", "forcing.type=sinusoidal",
            "forcing.amplitude=[0.0, 10.0, 0.0]", f"forcing.period={period}",
            f"time.integrator={integrator}", f"time.dt={dt}", f"time.t_end={t_end}",
            f'forcing.within_step="{within}"',
            f"output.trajectory_every={every}", "output.snapshot_every=0",
            "output.rigid_velocity_every=0", f"output.fit_window=[0.0, {t_end}]"] + sets
    cmd = [str(pathlib.Path(build, "apps", "capsflow")), "run",
           str(ROOT / "examples" / "fig2bc_sinusoidal.toml"), "--out", str(folder), "--quiet"]
    if folder.exists():
        cmd.append("--resume")
    for k in keys:
        cmd += ["--set", k]
    subprocess.run(cmd, check=True)
    return folder


def common_rows(t_ref, t_run):
    """Index pairs of rows at the same multiple of ROW_SPACING."""
    def keyed(t):
        return {round(v / ROW_SPACING): i for i, v in enumerate(t)
                if abs(v / ROW_SPACING - round(v / ROW_SPACING)) < 1e-6}
    a, b = keyed(t_ref), keyed(t_run)
    shared = sorted(set(a) & set(b))
    return np.array([a[k] for k in shared], int), np.array([b[k] for k in shared], int)


def compare(ref, run, period):
    """The differences of trajectory `run` from `ref` (dicts of columns)."""
    ia, ib = common_rows(ref["t"], run["t"])
    if len(ia) < 2:
        raise ValueError("the runs share fewer than two trajectory rows")
    dr = np.sqrt(sum((ref[c][ia] - run[c][ib]) ** 2 for c in ("xc", "yc", "zc")))
    sink_ref = period_displacements({"t": ref["t"][ia], "zc": ref["zc"][ia]}, period)
    sink_run = period_displacements({"t": run["t"][ib], "zc": run["zc"][ib]}, period)
    return {"t_compared": float(ref["t"][ia[-1]]),
            "max_dr_c": float(dr.max()), "dr_c_end": float(dr[-1]),
            "max_d_taylor": float(np.abs(ref["taylor"][ia] - run["taylor"][ib]).max()),
            "sinking_per_period": sink_run.tolist(),
            "sinking_error": float(np.abs(sink_run - sink_ref).max() / np.abs(sink_ref).max())}


def table(results):
    lines = ["| run | dt | stages | evaluations per unit t | wall s per unit t | t compared "
             "| max abs dr_c | dr_c at end | max abs d taylor | sinking error |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        d = r.get("difference")
        cells = ([f"{d['t_compared']:.2f}", f"{d['max_dr_c']:.2e}", f"{d['dr_c_end']:.2e}",
                  f"{d['max_d_taylor']:.2e}", f"{d['sinking_error']:.1e}"] if d
                 else ["reference"] + [""] * 4)
        lines.append(f"| {r['name']} | {r['dt']:g} | {r['stages']} | {r['evaluations_per_unit_t']:.0f} "
                     f"| {r['wall_seconds_per_unit_t']:.3g} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def describe(folder, integrator, dt, within, t_end):
    summary = json.loads((folder / "summary.json").read_text())
    stages = summary.get("time_step_stability", {}).get("stages") or (4 if integrator == "rk4" else 2)
    return {"name": run_name(integrator, dt, within), "integrator": integrator, "dt": dt,
            "within_step": within, "stages": int(stages),
            "evaluations_per_unit_t": stages / dt,
            "wall_seconds_per_unit_t": summary["wall_seconds"] / t_end,
            "code_version": summary["code_version"]}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("build")
    p.add_argument("out")
    p.add_argument("runs", nargs="+", type=parse_run, help="INTEGRATOR:DT, the reference first")
    p.add_argument("--level", type=int, default=4)
    p.add_argument("--t-end", type=float, default=0.6)
    p.add_argument("--period", type=float, default=0.3)
    p.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE")
    p.add_argument("--json", action="store_true", help="print JSON instead of the Markdown table")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    results, ref = [], None
    for integrator, dt, within in args.runs:
        folder = run_one(args.build, args.out, args.level, integrator, dt, within, args.t_end,
                         args.period, args.sets)
        r = describe(folder, integrator, dt, within, args.t_end)
        trajectory = read_trajectory(folder / "trajectory.csv")
        if ref is None:
            ref = trajectory
        else:
            r["difference"] = compare(ref, trajectory, args.period)
        results.append(r)
    report = {"level": args.level, "t_end": args.t_end, "period": args.period, "runs": results}
    (pathlib.Path(args.out) / "comparison.json").write_text(json.dumps(report, indent=1))
    sys.stdout.write(json.dumps(report, indent=1) + "\n" if args.json else table(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
