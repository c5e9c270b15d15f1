#!/usr/bin/python3
"""Where each of a run's threads spends its time: `perf record` of a capsflow run, then the share
of every thread's samples per function, with libgomp's (a thread waiting at a barrier or for the
next parallel region) summed into one row.

  /usr/bin/python3 docs/notes/two-core-step/thread_profile.py BUILD OUT.json [--t-end 0.5]

Runs docs/notes/isotropic-mesh/level4_realisation.toml (level 4, isotropic, mixed, from the
settled capsule) to t_end on all cores under `perf record -F 300 -g`.
"""
import argparse
import collections
import json
import os
import shutil
import subprocess
import tempfile

CONFIG = "docs/notes/isotropic-mesh/level4_realisation.toml"


def samples(perf_data):
    """(thread id, leaf function, shared object) per sample."""
    text = subprocess.run(["perf", "script", "-i", perf_data, "-F", "tid,ip,sym,dso"],
                          capture_output=True, text=True, check=True).stdout
    out, tid, leaf_seen = [], None, True
    for line in text.splitlines():
        if not line.strip():
            continue
        if not line[0].isspace():
            tid, leaf_seen = int(line.split()[0]), False
        elif not leaf_seen:
            leaf_seen = True
            frame = line.strip().split(" ", 1)[-1]
            out.append((tid, frame))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("build")
    p.add_argument("out")
    p.add_argument("--t-end", type=float, default=0.5)
    args = p.parse_args()
    folder = tempfile.mkdtemp()
    try:
        perf_data = os.path.join(folder, "perf.data")
        run = os.path.join(folder, "run")
        subprocess.run(["perf", "record", "-F", "300", "-g", "-o", perf_data,
                        os.path.join(args.build, "apps", "capsflow"), "run", CONFIG, "--set",
                        f"time.t_end={args.t_end}", "--out", run],
                       capture_output=True, check=True)
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)
        per_thread = collections.defaultdict(collections.Counter)
        for tid, frame in samples(perf_data):
            name = "libgomp (waiting)" if "libgomp" in frame else frame.split(" (")[0][:90]
            per_thread[tid][name] += 1
    finally:
        shutil.rmtree(folder)
    threads = []
    for tid, counts in sorted(per_thread.items(), key=lambda kv: -sum(kv[1].values())):
        total = sum(counts.values())
        threads.append({"samples": total,
                        "share": {k: v / total for k, v in counts.most_common(20)}})
    report = {"code_version": summary["code_version"], "config": CONFIG, "t_end": args.t_end,
              "ms_per_step_under_perf": 1000.0 / summary["steps_per_second"],
              "threads": threads}
    with open(args.out, "w") as f:
        json.dump(report, f, indent=1)
    for k, t in enumerate(threads):
        print(f"thread {k}: {t['samples']} samples")
        for name, share in list(t["share"].items())[:12]:
            print(f"  {100 * share:5.1f} %  {name}")


if __name__ == "__main__":
    main()
