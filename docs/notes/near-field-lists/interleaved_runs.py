#!/usr/bin/python3
"""Same-window comparison of two builds of capsflow: benchmark rows and a real run, interleaved.

Runs each build's capsule_step_bench rows (IntegratorStep* at levels 4 and 5) and a level-4
realisation segment (docs/notes/isotropic-mesh/level4_realisation.toml, t = 0..0.5, mixed
precision, isotropic mesh, from the settled capsule), alternating the two builds `rounds` times,
and writes the medians and per-round ratios (new / old) as JSON.

  /usr/bin/python3 docs/notes/near-field-lists/interleaved_runs.py OLD_BUILD NEW_BUILD OUT.json
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import tempfile

ROWS = ("IntegratorStep(Rk2Isotropic|Rk2IsotropicMixed|Rk2Mixed)/level:4/threads:0"
        "|IntegratorStepRkcIsotropicMixed/level:5/threads:0")
CONFIG = "docs/notes/isotropic-mesh/level4_realisation.toml"


def bench(build):
    out = subprocess.run([os.path.join(build, "bench", "capsule_step_bench"),
                          f"--benchmark_filter={ROWS}", "--benchmark_min_time=1",
                          "--benchmark_format=json"], capture_output=True, text=True, check=True)
    return {r["name"]: r["real_time"] for r in json.loads(out.stdout)["benchmarks"]}


def realisation_segment(build):
    folder = tempfile.mkdtemp()
    try:
        subprocess.run([os.path.join(build, "apps", "capsflow"), "run", CONFIG, "--set",
                        "time.t_end=0.5", "--out", os.path.join(folder, "run")],
                       capture_output=True, check=True)
        with open(os.path.join(folder, "run", "summary.json")) as f:
            return 1000.0 / json.load(f)["steps_per_second"]
    finally:
        shutil.rmtree(folder)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("out")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    samples = {"old": {}, "new": {}}
    for _ in range(args.rounds):
        for label in ("old", "new"):
            build = getattr(args, label)
            rows = bench(build)
            rows["realisation segment ms/step"] = realisation_segment(build)
            for name, value in rows.items():
                samples[label].setdefault(name, []).append(value)
    table = {}
    for name in samples["old"]:
        old, new = samples["old"][name], samples["new"][name]
        table[name] = {"old_ms": statistics.median(old), "new_ms": statistics.median(new),
                       "ratio_of_medians": statistics.median(new) / statistics.median(old),
                       "round_ratios": [n / o for o, n in zip(old, new)]}
    with open(args.out, "w") as f:
        json.dump({"old": args.old, "new": args.new, "rounds": args.rounds, "rows": table}, f,
                  indent=1)
    for name, r in table.items():
        print(f"{name:60s} {r['old_ms']:8.2f} {r['new_ms']:8.2f} {r['ratio_of_medians']:.3f}")


if __name__ == "__main__":
    main()
