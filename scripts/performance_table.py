#!/usr/bin/env python3
"""What a realisation costs per mesh level, integrator and precision: the table of
docs/performance.md, from one run of bench/capsule_step_bench.

Runs the IntegratorStep benchmarks (rk2 at the level's default dt, rkc at dt 5e-4, double and
mixed, on the stretched icosphere and on the isotropic mesh, where rk2 also takes dt 5e-4 or
kStabilityMargin of its limit) on all cores together with MembraneSelf (the floor of the near and
far field, icosphere only) and prints a Markdown table: ms per step, steps per unit time, hours per realisation of t = 0..50, the rkc / rk2
ratio, and the floor of each (the stages' membrane self-interactions at the FMA peak, the sphere's
parts and the membrane forces not counted). rk2 is the baseline measured in the same run.

Usage:
  /usr/bin/python3 scripts/performance_table.py BUILD [--levels 2,3,4,5] [--json OUT.json]
  /usr/bin/python3 scripts/performance_table.py --from-json OUT.json   # format a saved run
"""

import argparse
import json
import subprocess
import sys

REALISATION_TIME = 50.0  # bench/capsule_step_bench.cpp: kRealisationTime


def run_bench(build, levels, repetitions):
    pattern = "|".join(str(level) for level in levels)
    flt = (f"^(IntegratorStep(Rk2|Rkc)(Isotropic)?(Mixed)?|MembraneSelf)/level:({pattern})"
           "/threads:0")
    cmd = [f"{build}/bench/capsule_step_bench", f"--benchmark_filter={flt}",
           "--benchmark_format=json", "--benchmark_min_time=0.2",
           # Interleaved repetitions: a slow spell of a shared machine spreads over every row
           # instead of falling on the first benchmarks.
           "--benchmark_enable_random_interleaving=true",
           f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true"]
    report = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    version = subprocess.run([f"{build}/apps/capsflow", "--version"], capture_output=True,
                             text=True)
    report["context"]["capsflow_version"] = version.stdout.strip() or "unknown"
    return report


def medians(report):
    """name -> benchmark row (the median where repetitions were run)."""
    rows = {}
    for r in report["benchmarks"]:
        if r.get("run_type") == "aggregate" and r.get("aggregate_name") != "median":
            continue
        rows[r.get("run_name", r["name"])] = r
    return rows


def to_ms(row):
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[row["time_unit"]]
    return row["real_time"] * scale


def realisation_hours(ms_per_step, dt):
    return ms_per_step * 1e-3 * (REALISATION_TIME / dt) / 3600.0


def table(report):
    rows = medians(report)
    levels = sorted({int(name.split("/")[1].split(":")[1]) for name in rows
                     if name.startswith("IntegratorStep")})
    out = ["| level | mesh | precision | rk2 dt | rk2 ms / step | rk2 h | rk2 floor h | rkc stages "
           "| rkc ms / step | rkc h | rkc floor h | rkc / rk2 |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    cases = [(mesh, mesh_suffix, precision, suffix)
             for mesh, mesh_suffix in (("icosphere", ""), ("isotropic", "Isotropic"))
             for precision, suffix in (("double", ""), ("mixed", "Mixed"))]
    for level in levels:
        self_row = rows.get(f"MembraneSelf/level:{level}/threads:0/real_time")
        for mesh, mesh_suffix, precision, suffix in cases:
            name = f"{mesh_suffix}{suffix}/level:{level}/threads:0/real_time"
            rk2 = rows.get(f"IntegratorStepRk2{name}")
            rkc = rows.get(f"IntegratorStepRkc{name}")
            if rk2 is None or rkc is None:
                continue
            h2 = realisation_hours(to_ms(rk2), rk2["dt"])
            hc = realisation_hours(to_ms(rkc), rkc["dt"])

            def floor(row):
                # step_floor_ms: two self-interactions at the floor (one rk2 step), double on
                # the icosphere only.
                if self_row is None or precision != "double" or mesh != "icosphere":
                    return "-"
                ms = self_row["step_floor_ms"] * row["stages"] / 2.0
                return f"{realisation_hours(ms, row['dt']):.3g}"

            out.append(f"| {level} | {mesh} | {precision} | {rk2['dt']:.3g} | {to_ms(rk2):.3g} | {h2:.3g} "
                       f"| {floor(rk2)} | {int(rkc['stages'])} | {to_ms(rkc):.3g} | {hc:.3g} "
                       f"| {floor(rkc)} | {hc / h2:.2f} |")
    context = report.get("context", {})
    head = (f"capsflow {context.get('capsflow_version', '?')}, "
            f"{context.get('num_cpus', '?')} cores at {context.get('mhz_per_cpu', '?')} MHz, "
            f"{context.get('date', '?')}; h = hours of one realisation of t = 0..50 on all cores; "
            f"rkc at dt {rows_dt(rows, 'Rkc')}")
    return head + "\n\n" + "\n".join(out) + "\n"


def rows_dt(rows, kind):
    dts = sorted({r["dt"] for n, r in rows.items()
                  if n.startswith(f"IntegratorStep{kind}") and "Isotropic" not in n})
    return ", ".join(f"{dt:g}" for dt in dts)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("build", nargs="?")
    p.add_argument("--levels", default="2,3,4,5")
    p.add_argument("--repetitions", type=int, default=3)
    p.add_argument("--json", help="also save the benchmark's JSON here")
    p.add_argument("--from-json", help="format a saved benchmark JSON instead of running")
    args = p.parse_args()
    if args.from_json:
        with open(args.from_json) as f:
            report = json.load(f)
    elif args.build:
        report = run_bench(args.build, [int(v) for v in args.levels.split(",")], args.repetitions)
        if args.json:
            with open(args.json, "w") as f:
                json.dump(report, f, indent=1)
    else:
        p.error("give BUILD or --from-json")
    sys.stdout.write(table(report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
