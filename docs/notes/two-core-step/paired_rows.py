#!/usr/bin/python3
"""Two builds' capsule_step_bench rows alternated in short pairs: the median of the per-pair
ratios (new / old) resists a shared machine's minute-to-minute speed changes better than medians
of long rounds.

  /usr/bin/python3 docs/notes/two-core-step/paired_rows.py OLD_BUILD NEW_BUILD OUT.json \
      [--pairs 15] [--filter REGEX]
"""
import argparse
import json
import os
import statistics
import subprocess

DEFAULT_ROWS = ("IntegratorStepRk2IsotropicMixed/level:4/threads:0"
                "|IntegratorStepRk2Isotropic/level:4/threads:0"
                "|IntegratorStepRkcIsotropicMixed/level:5/threads:0")


def bench(build, rows):
    out = subprocess.run([os.path.join(build, "bench", "capsule_step_bench"),
                          f"--benchmark_filter={rows}", "--benchmark_min_time=0.3",
                          "--benchmark_format=json"], capture_output=True, text=True, check=True)
    return {r["name"]: r["real_time"] for r in json.loads(out.stdout)["benchmarks"]}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("old")
    p.add_argument("new")
    p.add_argument("out")
    p.add_argument("--pairs", type=int, default=15)
    p.add_argument("--filter", default=DEFAULT_ROWS)
    args = p.parse_args()
    ratios, times = {}, {"old": {}, "new": {}}
    for k in range(args.pairs):
        # Alternate which build goes first, so that a drifting speed does not favour one.
        order = ("old", "new") if k % 2 == 0 else ("new", "old")
        pair = {label: bench(getattr(args, label), args.filter) for label in order}
        for name in pair["old"]:
            ratios.setdefault(name, []).append(pair["new"][name] / pair["old"][name])
            for label in ("old", "new"):
                times[label].setdefault(name, []).append(pair[label][name])
    report = {"old": args.old, "new": args.new, "pairs": args.pairs, "rows": {}}
    for name, r in ratios.items():
        q = statistics.quantiles(r, n=4)
        report["rows"][name] = {"median_ratio": statistics.median(r), "quartiles": [q[0], q[2]],
                                "old_median_ms": statistics.median(times["old"][name]),
                                "new_median_ms": statistics.median(times["new"][name]),
                                "ratios": r}
        print(f"{name:62s} {statistics.median(times['old'][name]):8.2f} "
              f"{statistics.median(times['new'][name]):8.2f}  ratio {statistics.median(r):.3f} "
              f"(quartiles {q[0]:.3f} .. {q[2]:.3f})")
    with open(args.out, "w") as f:
        json.dump(report, f, indent=1)


if __name__ == "__main__":
    main()
