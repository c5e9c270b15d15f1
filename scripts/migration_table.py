#!/usr/bin/python3
"""Migration-velocity table (A, tau, u_z per realisation) from ensemble folders, relative to an
unforced run: the input of `capsflow theory --fit` (paper Fig. 4, docs/theory.md §7).

Every realisation's u_z is the least-squares slope of z_c over the window minus the slope of the
unforced run (--baseline: same mesh, dt and settings, forcing.type = "none") over the same window,
which removes the settling transient common to both (docs/validation.md). A is the largest
per-direction amplitude of forcing.amplitude (A_z = 0 runs: A = A_x = A_y), tau is forcing.tau,
both read from each realisation's resolved config.toml. Only completed realisations are used.

Usage: scripts/migration_table.py ENSEMBLE_DIR... --baseline NULL_RUN [--window 15:50] --out TABLE.csv
"""
import argparse
import csv
import json
import os
import sys

import numpy as np


def config_value(run, section, key):
    section_now = None
    with open(os.path.join(run, "config.toml")) as f:
        for line in f:
            line = line.strip()
            if line.startswith("["):
                section_now = line.strip("[]")
            elif section_now == section and line.startswith(key + " "):
                return line.split("=", 1)[1].strip()
    raise KeyError(f"{section}.{key} not in {run}/config.toml")


def z_slope(run, start, end):
    with open(os.path.join(run, "trajectory.csv")) as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["t"]) for r in rows])
    z = np.array([float(r["zc"]) for r in rows])
    sel = (t >= start) & (t <= end)
    if sel.sum() < 3:
        raise ValueError(f"{run}: fewer than 3 trajectory rows in [{start}, {end}]")
    return np.polyfit(t[sel], z[sel], 1)[0]


def completed(run):
    try:
        with open(os.path.join(run, "summary.json")) as f:
            return json.load(f).get("status") == "completed"
    except FileNotFoundError:
        return False


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("ensembles", nargs="+")
    p.add_argument("--baseline", required=True)
    p.add_argument("--window", default="15:50")
    p.add_argument("--out", required=True)
    args = p.parse_args()
    start, end = (float(x) for x in args.window.split(":"))
    if not completed(args.baseline):
        sys.exit(f"error: baseline {args.baseline} is not a completed run")
    u_base = z_slope(args.baseline, start, end)
    rows = []
    for ensemble in args.ensembles:
        for name in sorted(os.listdir(ensemble)):
            run = os.path.join(ensemble, name)
            if not name.startswith("realization_") or not completed(run):
                continue
            amplitude = json.loads(config_value(run, "forcing", "amplitude"))
            tau = float(config_value(run, "forcing", "tau"))
            rows.append((max(abs(a) for a in amplitude), tau, z_slope(run, start, end) - u_base, run))
    if not rows:
        sys.exit("error: no completed realisations in " + ", ".join(args.ensembles))
    tmp = args.out + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["A", "tau", "u_z", "run"])
        for a, tau, u, run in rows:
            w.writerow([f"{a:.10g}", f"{tau:.10g}", f"{u:.10g}", run])
    os.replace(tmp, args.out)
    print(f"{len(rows)} realisations, baseline u_z = {u_base:.6g} over [{start}, {end}] -> {args.out}")


if __name__ == "__main__":
    main()
