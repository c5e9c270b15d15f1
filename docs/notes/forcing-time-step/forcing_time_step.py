#!/usr/bin/python3
"""How much does the random forcing's time step move the migration?

The forcing K_n of the paper (Eq. 1-2) is sampled at the step times and seen between them as
their linear interpolant, so a run at a larger dt sees a different forcing, not only a coarser
integration. This runs pairs that share one noise path: an exact unit-variance OU path sampled
at the finest dt, fed (as a Python body acceleration, b = (A_x K_x, A_y K_y, -1)) to runs at dt,
2 dt and 4 dt, each of which sees only every (its dt / finest dt)-th sample, linearly interpolated,
as a native run at that dt would. The paired difference of u_z is the effect of the forcing's
discretisation (the integrator's own error at these dt is below 1e-4 of u_z,
docs/notes/rkc-integrator.md).

Usage: PYTHONPATH=build/python /usr/bin/python3 docs/notes/forcing-time-step/forcing_time_step.py \
         OUT.json [--realizations 16] [--jobs 2] [--level 1] [--t-end 20] [--window 4 20]
"""
import argparse
import json
import math
import multiprocessing
import os

import numpy as np

import capsflow

CONFIG = "examples/demo.toml"   # Fig. 2a: A = (10, 10, 0), tau = 3.15e-3, t = 0..20, fit 4..20
DTS = (2.5e-4, 5e-4, 1e-3)
WINDOW = (4.0, 20.0)
SAMPLE_EVERY = 0.05


def ou_path(rng, tau, dt, steps):
    phi = math.exp(-dt / tau)
    k = np.empty((steps + 1, 2))
    k[0] = rng.standard_normal(2)
    noise = rng.standard_normal((steps, 2)) * math.sqrt(1.0 - phi * phi)
    for n in range(steps):
        k[n + 1] = phi * k[n] + noise[n]
    return k


def one_realization(args):
    level, realization, t_end, window = args
    config = capsflow.Config.load(CONFIG).with_overrides(
        [f"mesh.membrane_level={level}", f"time.t_end={t_end}"])
    amplitude = (10.0, 10.0)
    tau = 3.15e-3
    fine = DTS[0]
    steps = int(round(t_end / fine))
    k = ou_path(np.random.default_rng(1000 + realization), tau, fine, steps)
    out = {"realization": realization}
    for dt in DTS:
        stride = int(round(dt / fine))
        samples = k[::stride].tolist()

        def b(t, samples=samples, dt=dt):
            # linear between the samples at the steps around t (stage times lie in [t_n, t_n+1])
            n = min(int(t / dt), len(samples) - 2)
            w = t / dt - n
            a, c = samples[n], samples[n + 1]
            return (amplitude[0] * ((1 - w) * a[0] + w * c[0]),
                    amplitude[1] * ((1 - w) * a[1] + w * c[1]), -1.0)

        out[f"{dt:g}"] = migration_velocity(config, dt, b, window)
    return out


def migration_velocity(config, dt, acceleration, window):
    """u fitted over `window` of a run at dt driven by the Python body acceleration b(t)."""
    sim = capsflow.Simulation(config.with_overrides([f"time.dt={dt}"]), acceleration=acceleration)
    rows = sim.run(callback=lambda s: (s.time, s.observables()["volume_centre"]),
                   every=int(round(SAMPLE_EVERY / dt)))
    t = np.array([r[0] for r in rows])
    centre = np.array([r[1] for r in rows]).T
    u = capsflow.fit_migration_velocity(t, centre, *window)
    return [float(v) for v in u["velocity"]]


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out")
    parser.add_argument("--realizations", type=int, default=16)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--level", type=int, default=1)
    parser.add_argument("--t-end", type=float, default=20.0)
    parser.add_argument("--window", type=float, nargs=2, default=WINDOW)
    args = parser.parse_args()
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    with multiprocessing.Pool(args.jobs) as pool:
        runs = pool.map(one_realization, [(args.level, r, args.t_end, tuple(args.window))
                                          for r in range(args.realizations)])
    uz = {f"{dt:g}": np.array([r[f"{dt:g}"][2] for r in runs]) for dt in DTS}
    n = len(runs)
    summary = {"config": CONFIG, "level": args.level, "realizations": n, "t_end": args.t_end,
               "window": list(args.window),
               "dts": DTS, "code_version": capsflow.__version__, "u_z_mean": {},
               "paired_difference_from_finest": {}}
    base = uz[f"{DTS[0]:g}"]
    for dt in DTS:
        v = uz[f"{dt:g}"]
        summary["u_z_mean"][f"{dt:g}"] = [float(v.mean()), float(v.std(ddof=1) / math.sqrt(n))]
        d = v - base
        summary["paired_difference_from_finest"][f"{dt:g}"] = [
            float(d.mean()), float(d.std(ddof=1) / math.sqrt(n)) if n > 1 else float("nan"),
            float(d.mean() / base.mean())]
    summary["runs"] = runs
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(summary, f, indent=1)
    os.replace(tmp, args.out)
    for dt in DTS:
        m, se = summary["u_z_mean"][f"{dt:g}"]
        dm, dse, rel = summary["paired_difference_from_finest"][f"{dt:g}"]
        print(f"dt {dt:g}: u_z {m:.4e} +- {se:.2e}; minus dt {DTS[0]:g}: {dm:+.3e} +- {dse:.2e} "
              f"({rel:+.3%} of u_z)")


if __name__ == "__main__":
    main()
