#!/usr/bin/python3
"""Mesh convergence of a migration velocity from ensembles that share their noise: the same
protocol at successive membrane levels (each halving the element size), realisation k driven by
the same forcing at every level. Per level the mean u_z over the realisations completed at all
levels; between levels the paired differences (their standard errors carry almost no noise); from
the last three levels the observed order p = log2(d_coarse / d_fine) of the mean differences and
the Richardson estimate of the limit, u_fine + d_fine / (2^p - 1).

Usage: scripts/mesh_ladder.py BUILD_DIR ENSEMBLE... [--window 5:30] [--labels 1,2,3] [--json]
ENSEMBLEs from coarse to fine (folders `capsflow analyze` reads). Uses the z component."""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_ensembles import analyze  # noqa: E402
from sample_mean import mean_and_error  # noqa: E402


def ladder(levels, labels):
    """levels: [{realisation: analysis row}] coarse to fine. Returns the table as a dict."""
    common = sorted(set.intersection(*(set(rows) for rows in levels)))
    if not common:
        raise ValueError("no realisation completed at every level")
    u = [[rows[k]["velocity"][2] for k in common] for rows in levels]
    out = {"realizations": common, "levels": [], "differences": []}
    for label, values in zip(labels, u):
        mean, error = mean_and_error(values)
        out["levels"].append({"label": label, "u_z": values, "mean": float(mean), "standard_error": float(error)})
    for i in range(1, len(u)):
        diff = [b - a for a, b in zip(u[i - 1], u[i])]
        mean, error = mean_and_error(diff)
        ratio = [b / a for a, b in zip(u[i - 1], u[i])]
        out["differences"].append({"from": labels[i - 1], "to": labels[i], "mean": float(mean),
                                   "standard_error": float(error), "ratios": ratio})
    if len(u) >= 3:
        out["observed_order"], out["richardson_limit"] = order_and_limit(
            out["differences"][-2]["mean"], out["differences"][-1]["mean"], out["levels"][-1]["mean"])
    return out


def order_and_limit(d_coarse, d_fine, u_fine):
    """From the changes over the last two halvings of the element size: the observed order and
    the Richardson limit, or (None, None) where they do not shrink monotonically (no asymptotic
    estimate)."""
    if d_coarse * d_fine > 0 and abs(d_fine) < abs(d_coarse):
        p = math.log2(d_coarse / d_fine)
        return p, u_fine + d_fine / (2.0 ** p - 1.0)
    return None, None


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("build")
    p.add_argument("ensembles", nargs="+")
    p.add_argument("--window", default=None, help="fit window START:END (default: each run's)")
    p.add_argument("--labels", default=None, help="comma-separated level names (default: the folders)")
    p.add_argument("--json", action="store_true")
    args = p.parse_args()
    labels = args.labels.split(",") if args.labels else args.ensembles
    if len(labels) != len(args.ensembles):
        sys.exit("mesh_ladder: --labels needs one name per ensemble")
    capsflow = os.path.join(args.build, "apps", "capsflow")
    try:
        result = ladder([analyze(capsflow, e, args.window) for e in args.ensembles], labels)
    except ValueError as e:
        sys.exit(f"mesh_ladder: {e}")
    if args.json:
        print(json.dumps(result, indent=1))
        return
    print(f"{len(result['realizations'])} realisations completed at every level: {', '.join(result['realizations'])}")
    for level in result["levels"]:
        per = " ".join(f"{v:+.3e}" for v in level["u_z"])
        print(f"{level['label']:>12}  u_z = {level['mean']:+.3e} +- {level['standard_error']:.1e}   ({per})")
    for d in result["differences"]:
        ratios = " ".join(f"{r:.3f}" for r in d["ratios"])
        print(f"{d['from']:>12} -> {d['to']}: paired difference {d['mean']:+.3e} +- {d['standard_error']:.1e}, ratios {ratios}")
    if "observed_order" in result:
        if result["observed_order"] is None:
            print("last three levels not monotone: no observed order")
        else:
            print(f"observed order {result['observed_order']:.2f}, Richardson limit {result['richardson_limit']:+.3e}")


if __name__ == "__main__":
    main()
