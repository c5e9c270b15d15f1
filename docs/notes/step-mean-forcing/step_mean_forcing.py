#!/usr/bin/python3
"""Does seeing the forcing's mean over each step remove the coarse step's bias?

forcing_time_step.py drives runs at dt 2.5e-4, 5e-4 and 1e-3 with one OU path, each seeing its
every (dt / 2.5e-4)-th sample linearly interpolated (forcing.within_step = "interpolated"). This
drives runs at a coarse dt with the same path's mean over each step, the value every stage of
the step sees (what forcing.within_step = "step_mean" does natively, with an exact draw of the
process's mean in place of the fine path's): the mean of the 2.5e-4 path's linear interpolant over
[t_n, t_n+1], a trapezoid over its samples. The realisations, seeds and fit are
forcing_time_step.py's, whose JSON holds the reference runs at 2.5e-4 (and the interpolated ones
at 5e-4 and 1e-3) for the paired differences.

Usage: PYTHONPATH=build/python /usr/bin/python3 docs/notes/step-mean-forcing/step_mean_forcing.py \
         REFERENCE.json OUT.json [--runs "step_mean 1e-3" "step_mean 5e-4" "interpolated 1e-3"]
         [--jobs 2]
"""
import argparse
import json
import math
import multiprocessing
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "forcing-time-step"))
import capsflow  # noqa: E402
from forcing_time_step import CONFIG, migration_velocity, ou_path  # noqa: E402

FINE = 2.5e-4
AMPLITUDE = (10.0, 10.0)
TAU = 3.15e-3


def step_mean_acceleration(k, dt):
    """b(t) for rk2 (Heun: each step calls t_n, then t_n+1) seeing the step's mean of the fine
    path. A call at t_n+1 right after the step's first call is that step's second stage."""
    stride = int(round(dt / FINE))
    steps = (len(k) - 1) // stride
    trapezoid = 0.5 * (k[:-1] + k[1:])[: steps * stride]
    means = trapezoid.reshape(steps, stride, 2).mean(axis=1)
    state = {"open_step": None}

    def b(t):
        n = int(round(t / dt))
        if abs(t / dt - n) > 1e-6:
            raise RuntimeError(f"a stage at t = {t} is not at a step's end: only rk2 is supported")
        if state["open_step"] == n - 1:
            state["open_step"] = None
            m = means[n - 1]
        else:
            state["open_step"] = n
            m = means[min(n, steps - 1)]
        return (AMPLITUDE[0] * m[0], AMPLITUDE[1] * m[1], -1.0)

    return b


def interpolated_acceleration(k, dt):
    stride = int(round(dt / FINE))
    samples = k[::stride]

    def b(t):
        n = min(int(t / dt), len(samples) - 2)
        w = t / dt - n
        v = (1 - w) * samples[n] + w * samples[n + 1]
        return (AMPLITUDE[0] * v[0], AMPLITUDE[1] * v[1], -1.0)

    return b


def one_realization(args):
    level, realization, t_end, window, runs = args
    config = capsflow.Config.load(CONFIG).with_overrides(
        [f"mesh.membrane_level={level}", f"time.t_end={t_end}"])
    k = ou_path(np.random.default_rng(1000 + realization), TAU, FINE, int(round(t_end / FINE)))
    out = {"realization": realization}
    for mode, dt in runs:
        make = step_mean_acceleration if mode == "step_mean" else interpolated_acceleration
        out[f"{mode} {dt:g}"] = migration_velocity(config, dt, make(k, dt), window)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("reference", help="forcing_time_step.py's JSON (level, realisations)")
    parser.add_argument("out")
    parser.add_argument("--runs", nargs="+",
                        default=["step_mean 1e-3", "step_mean 5e-4", "interpolated 1e-3"])
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    reference = json.load(open(args.reference))
    runs = [(mode, float(dt)) for mode, dt in (r.split() for r in args.runs)]
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    jobs = [(reference["level"], r["realization"], reference["t_end"], tuple(reference["window"]),
             runs) for r in reference["runs"]]
    with multiprocessing.Pool(args.jobs) as pool:
        results = pool.map(one_realization, jobs)
    base = np.array([r[f"{FINE:g}"][2] for r in reference["runs"]])
    n = len(base)
    summary = {"reference": os.path.basename(args.reference), "level": reference["level"],
               "realizations": n, "code_version": capsflow.__version__,
               "reference_code_version": reference["code_version"],
               "u_z_reference_mean": [float(base.mean()), float(base.std(ddof=1) / math.sqrt(n))],
               "paired_difference_from_reference": {}, "runs": results}
    for mode, dt in runs:
        key = f"{mode} {dt:g}"
        d = np.array([r[key][2] for r in results]) - base
        se = float(d.std(ddof=1) / math.sqrt(n))
        summary["paired_difference_from_reference"][key] = [
            float(d.mean()), se, float(d.mean() / base.mean()), se / abs(float(base.mean()))]
        print(f"{key}: minus interpolated {FINE:g}: {d.mean():+.3e} +- {se:.2e} "
              f"({d.mean() / base.mean():+.2%} +- {se / abs(base.mean()):.2%} of u_z)")
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(summary, f, indent=1)
    os.replace(tmp, args.out)


if __name__ == "__main__":
    main()
