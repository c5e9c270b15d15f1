#!/usr/bin/env python3
"""The atlas of the paper's open model choices (docs/reproduction/atlas.md reads its table).

Each choice (a set of configuration keys, CHOICES below) is scored at one membrane level on
  (i)   the A_z = 0 migration u_z: `realizations` runs of horizontal random forcing (A_x = A_y = 10)
        from the choice's own rest state, relative to its unforced run from the same state, over
        the window; paired with the baseline choice's runs (the same noise, run.seed and
        run.realization k) for ratio_to_baseline;
  (ii)  Fig. 2c's stroke order: sinusoidal forcing along the long axis (A' = 10, T = 1) from the
        rest state; over the half period in which the sphere moves out and back, the paper finds
        z_c falling on the out-stroke more than on the way back, and the frozen-shape V_z large and
        downward on the out-stroke, small and upward on the way back (both must hold);
  (iii) the growth of u_z from a1/a2 = 3 to 4 (the same noise, each from its own rest state);
  (iv)  beside them, u_axis: the drift along the long axis (x) of the forced runs.
(ii) and (iii) are run at membrane level 2 only; at finer levels a choice gets (i) and (iv).
Rest states are the held ones of capsflow.rest_state (the twisted state unforced runs settle
into), or the symmetric one where no held one is found (recorded as "start" in the JSON).

Every run is a `capsflow run` folder under OUT/<choice>_L<level>/; rerunning skips finished runs
and resumes interrupted ones, so the atlas can be built over several sessions. The table is
written to --table (CSV, the columns of docs/reproduction/atlas.csv) and beside it as JSON with
every intermediate number, for every choice that has a folder under OUT (not only those run now).

Usage:
  PYTHONPATH=build/python:python /usr/bin/python3 scripts/reproduce_atlas.py BUILD OUT \\
      [--choices NAME ...] [--jobs 2] [--realizations 4] [--table docs/reproduction/atlas.csv]
  --list prints the choices; --analyze-only scores what has finished; --markdown prints the table
  as the report quotes it.
"""

import argparse
import concurrent.futures
import csv
import json
import math
import os
import pathlib
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sample_mean import mean_and_error  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"

# name, membrane level, overrides; "baseline" must come first at each level used. Within a phase
# the runs go in this order: the layouts and laws never scored before, then the earlier choices.
CHOICES = [
    ("baseline", 2, []),
    ("band_0.25", 2, ["capsule.spring_band=0.25"]),
    ("below_plane", 2, ["capsule.spring_region=below_plane", "capsule.spring_cut_height=0"]),
    ("displacement", 2, ["capsule.spring_law=displacement"]),
    ("displacement_below_plane", 2, ["capsule.spring_law=displacement",
                                     "capsule.spring_region=below_plane",
                                     "capsule.spring_cut_height=0"]),
    ("centre_anchors", 2, ["capsule.spring_anchor=centre"]),
    ("per_node_stiffness", 2, ["capsule.spring_weight=node"]),
    ("band_0.1", 2, ["capsule.spring_band=0.1"]),
    ("band_0.15", 2, ["capsule.spring_band=0.15"]),
    ("displacement_band_0.15", 2, ["capsule.spring_law=displacement", "capsule.spring_band=0.15"]),
    # Its springs' own stiff mode (rate ~5e3) is past rk2's limit at dt = 5e-4; rkc keeps the dt,
    # and with it the baseline's noise samples (K at step times).
    ("displacement_every_node", 2, ["capsule.spring_law=displacement", "capsule.spring_band=1.0",
                                    "time.integrator=rkc"]),
    ("skalak_c_0.1", 2, ["capsule.skalak_c=0.1"]),
    ("every_node", 2, ["capsule.spring_band=1.0"]),
    ("skalak_c_10", 2, ["capsule.skalak_c=10"]),
    ("springs_soft_4x", 2, ["capsule.spring_ratio=25"]),
    ("zero_spontaneous_curvature", 2, ["capsule.spontaneous_curvature=zero"]),
    ("baseline", 3, []),
    # The three largest of (i) at level 2, at level 3.
    ("band_0.25", 3, ["capsule.spring_band=0.25"]),
    ("skalak_c_0.1", 3, ["capsule.skalak_c=0.1"]),
    ("displacement_band_0.15", 3, ["capsule.spring_law=displacement", "capsule.spring_band=0.15"]),
    ("skalak_c_0.1_band_0.25", 3, ["capsule.skalak_c=0.1", "capsule.spring_band=0.25"]),
    # The same with rkc (the dt and the noise kept): its rk2 runs' meshes collapsed with the
    # stiffest rate at 99 % of rk2's limit; with rkc they collapse too, so it is not the time step.
    ("skalak_c_0.1_band_0.25_rkc", 3, ["capsule.skalak_c=0.1", "capsule.spring_band=0.25",
                                       "time.integrator=rkc"]),
]
SPHERE_LEVEL = {1: 1, 2: 1, 3: 2, 4: 2}
SCORED_LEVEL = 2  # stroke order and aspect growth at this level and below; finer: u_z only
COLUMNS = ["choice", "level", "u_z", "se", "ratio_to_baseline", "stroke_order_matches",
           "aspect_growth", "u_axis"]


def common_settings(level, aspect):
    return ["mesh.membrane_level=%d" % level, "mesh.sphere_level=%d" % SPHERE_LEVEL[level],
            "capsule.axis=x", "capsule.aspect_ratio=%g" % aspect, "solver.volume_correction=true",
            "time.dt=5e-4", "output.snapshot_every=0", "output.checkpoint_every=4000"]


def sets(keys):
    return [a for k in keys for a in ("--set", k)]


def status(run_dir):
    """summary.json's status ("completed", "diverged", ...) or None for a run not finished."""
    try:
        return json.loads((run_dir / "summary.json").read_text()).get("status")
    except (OSError, ValueError):
        return None


def completed(run_dir):
    return status(run_dir) == "completed"


def diverged_runs(folder):
    """The runs under folder that stopped with a diverged state, and capsflow's reason."""
    out = []
    for summary in sorted(folder.rglob("summary.json")):
        s = json.loads(summary.read_text())
        if s.get("status") == "diverged":
            out.append(f"{summary.parent.relative_to(folder)}: {s.get('message', 'diverged')}")
    return out


class Atlas:
    def __init__(self, build, out, realizations, t_end=30.0, fit_start=5.0, sinusoidal_t_end=3.0):
        self.capsflow = str(pathlib.Path(build, "apps", "capsflow").resolve())
        self.python_path = os.pathsep.join([str(pathlib.Path(build, "python").resolve()),
                                            str(ROOT / "python")])
        self.out = pathlib.Path(out)
        self.realizations = realizations
        self.t_end = t_end
        self.window = (fit_start, t_end)
        self.sinusoidal_t_end = sinusoidal_t_end

    def folder(self, name, level):
        return self.out / f"{name}_L{level}"

    def rest_state(self, name, level, overrides, aspect):
        """The rest state's file: the held (twisted) one, or where L-BFGS finds none (a narrow
        radial ring barely holds the twist) the symmetric (untwisted) one, the mode written
        beside it; raises RuntimeError with rest_state.py's messages where neither exists."""
        path = self.folder(name, level) / f"rest_a{aspect:g}.h5"
        failure = path.with_suffix(".failed")
        if failure.is_file():
            raise RuntimeError(failure.read_text())
        messages = []
        for mode in ("held", "symmetric"):
            if path.is_file():
                break
            path.parent.mkdir(parents=True, exist_ok=True)
            cmd = [sys.executable, str(ROOT / "scripts" / "rest_state.py"),
                   str(EXAMPLES / "fig2a_az0.toml"), "--out", str(path), "--mode", mode]
            cmd += sets(common_settings(level, aspect) + overrides)
            env = dict(os.environ, PYTHONPATH=self.python_path, OMP_NUM_THREADS="1")
            done = subprocess.run(cmd, env=env, capture_output=True, text=True)
            if done.returncode == 0:
                path.with_suffix(".mode").write_text(mode)
            else:
                messages.append(f"{mode}: {done.stderr.strip()[-300:]}")
        if not path.is_file():
            failure.write_text(f"a1/a2 = {aspect:g}: " + "; ".join(messages))
            raise RuntimeError(failure.read_text())
        return path

    def runs(self, name, level, overrides):
        """The runs of one choice: (phase, folder, command), unfinished ones only. Above
        SCORED_LEVEL only the migration (i) is run. Phase 0 scores features (i) and (ii), phase 1
        adds the a1/a2 = 4 runs of (iii), phase 2 the finer levels: run in phase order, a bounded
        session scores every choice on the cheaper features first."""
        base = self.folder(name, level)
        todo = []
        for aspect in (3, 4) if level <= SCORED_LEVEL else (3,):
            start = self.rest_state(name, level, overrides, aspect)
            keys = common_settings(level, aspect) + overrides + [
                f"run.initial_state={start.resolve()}", f"time.t_end={self.t_end:g}",
                f"output.fit_window=[{self.window[0]:g},{self.window[1]:g}]"]
            phase = 2 if level > SCORED_LEVEL else (0 if aspect == 3 else 1)
            todo.append((phase, base / f"null_a{aspect}", "fig2a_az0.toml",
                         keys + ["forcing.type=none"]))
            for k in range(self.realizations):
                todo.append((phase, base / f"az0_a{aspect}" / f"realization_{k:04d}",
                             "fig2a_az0.toml",
                             keys + [f"run.realization={k}"]))
        if level <= SCORED_LEVEL:
            start = self.rest_state(name, level, overrides, 3)
            todo.append((0, base / "sinusoidal", "fig2bc_sinusoidal.toml",
                         common_settings(level, 3) + overrides + [
                             f"run.initial_state={start.resolve()}",
                             f"time.t_end={self.sinusoidal_t_end:g}",
                             f"output.fit_window=[1,{self.sinusoidal_t_end:g}]"]))
        return [(phase, d, [self.capsflow, "run", str(EXAMPLES / example), "--out", str(d),
                            "--quiet"] + sets(keys)) for phase, d, example, keys in todo
                if status(d) not in ("completed", "diverged")]  # a diverged run would again

    def execute(self, run_dir, cmd):
        run_dir.parent.mkdir(parents=True, exist_ok=True)
        if (run_dir / "checkpoint.h5").is_file():
            cmd = cmd + ["--resume"]
        elif run_dir.exists():
            cmd = cmd + ["--overwrite"]
        env = dict(os.environ, OMP_NUM_THREADS="1")
        done = subprocess.run(cmd, env=env, capture_output=True, text=True)
        if done.returncode != 0:
            return run_dir, f"exit {done.returncode}: {done.stderr.strip()[-400:]}"
        return run_dir, None

    def velocities(self, ensemble, baseline):
        """Per-realisation velocity (3,) relative to the baseline run, by name, of the completed
        realisations only (analyze also fits a run still going or diverged, over the part of the
        window it reached)."""
        cmd = [self.capsflow, "analyze", str(ensemble), "--baseline", str(baseline),
               "--window", f"{self.window[0]:g}:{self.window[1]:g}", "--json"]
        result = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        return {r["directory"]: np.array(r["velocity"]) for r in result["realizations"]
                if r["status"] == "completed" and r.get("velocity") is not None}


def stroke_order(run_dir):
    """Whether a sinusoidal run's half period has the paper's stroke order, and its numbers."""
    from capsflow_plots import fig2  # needs PYTHONPATH=BUILD/python:python

    r = fig2.plot_fig2c(run_dir, run_dir / "fig2c")
    numbers = {"dz_out": r["dz_first_quarter"], "dz_back": r["dz_second_quarter"],
               "rigid_dz_out": r["rigid_dz_first_quarter"],
               "rigid_dz_back": r["rigid_dz_second_quarter"]}
    return paper_stroke_order(**numbers), numbers


def paper_stroke_order(dz_out, dz_back, rigid_dz_out, rigid_dz_back):
    """Fig. 2c: z_c falls more on the out-stroke than on the way back, and the frozen shape moves
    down on the out-stroke and less, upward, on the way back."""
    return bool(dz_out < dz_back and rigid_dz_out < 0.0 < rigid_dz_back
                and abs(rigid_dz_out) > abs(rigid_dz_back))


def paired_ratio(numerator, denominator):
    """mean(a) / mean(b) over the realisations both have, with the delta-method standard error of
    the paired values (the noise they share cancels)."""
    names = sorted(set(numerator) & set(denominator))
    if len(names) < 2:
        return None, None
    a = np.array([numerator[k] for k in names])
    b = np.array([denominator[k] for k in names])
    ratio = a.mean() / b.mean()
    spread = a / a.mean() - b / b.mean()
    return float(ratio), float(abs(ratio) * spread.std(ddof=1) / math.sqrt(len(names)))


def mean_se(values):
    """mean_and_error of a sample of numbers, or (None, None) below 2 values (a table's blank)."""
    v = list(values)
    if len(v) < 2:
        return None, None
    mean, error = mean_and_error(v)
    return float(mean), float(error)


def score(atlas, choices, failures):
    rows, details = [], []
    baseline_uz = {}
    for name, level, overrides in choices:
        base = atlas.folder(name, level)
        entry = {"choice": name, "level": level, "overrides": overrides,
                 "failure": failures.get((name, level)), "diverged": diverged_runs(base)}
        u = {}
        for aspect in (3, 4):
            ens, null = base / f"az0_a{aspect}", base / f"null_a{aspect}"
            if completed(null) and ens.is_dir():
                u[aspect] = atlas.velocities(ens, null)
        uz3 = {k: v[2] for k, v in u.get(3, {}).items()}
        if name == "baseline":
            baseline_uz[level] = uz3
        m, se = mean_se(uz3.values())
        entry["u_z"], entry["se"] = m, se
        entry["ratio_to_baseline"], entry["ratio_se"] = paired_ratio(uz3, baseline_uz.get(level, {}))
        uz4 = {k: v[2] for k, v in u.get(4, {}).items()}
        entry["aspect_growth"], entry["aspect_growth_se"] = paired_ratio(uz4, uz3)
        entry["u_axis"], entry["u_axis_se"] = mean_se(v[0] for v in u.get(3, {}).values())
        entry["realizations"] = len(uz3)
        entry["start"] = {f"a{a}": (base / f"rest_a{a}.mode").read_text()
                          for a in (3, 4) if (base / f"rest_a{a}.mode").is_file()}
        sinusoidal = base / "sinusoidal"
        entry["stroke_order_matches"] = None
        if completed(sinusoidal):
            entry["stroke_order_matches"], entry["stroke"] = stroke_order(sinusoidal)
        details.append(entry)
        rows.append({c: entry[c] for c in COLUMNS})
    return rows, details


def run_code_versions(folder):
    """The capsflow versions that made the runs under folder (their summary.json)."""
    versions = set()
    for summary in folder.rglob("summary.json"):
        try:
            versions.add(json.loads(summary.read_text()).get("code_version"))
        except (OSError, ValueError):
            pass
    return sorted(v for v in versions if v)


def write_table(rows, details, table, window, run_versions):
    table = pathlib.Path(table)
    table.parent.mkdir(parents=True, exist_ok=True)
    fmt = lambda v: "" if v is None else (f"{v:.4g}" if isinstance(v, float) else str(v))  # noqa
    tmp = table.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: fmt(v) for k, v in r.items()})
    tmp.replace(table)
    code = subprocess.run(["git", "-C", str(ROOT), "describe", "--always", "--dirty"],
                          capture_output=True, text=True).stdout.strip()
    js = table.with_suffix(".json")
    tmp = js.with_suffix(".json.tmp")
    tmp.write_text(json.dumps({"scored_by_code_version": code, "run_code_versions": run_versions,
                               "window": window, "choices": details},
                              indent=1) + "\n")
    tmp.replace(js)


PAPER_UZ = -4.6e-3  # c0 A^2 tau with the paper's c0 = -1.47e-2, A = 10, tau = 3.15e-3


def markdown(details):
    """The atlas as a Markdown table (the report's page quotes it), from write_table's details."""
    def pm(value, error, fmt, error_fmt="%.1e"):
        if value is None:
            return ""
        return fmt % value + ("" if error is None else " +- " + error_fmt % error)

    lines = ["| choice | level | start | runs | u_z | x baseline | x paper "
             "| Fig. 2c order (V_z out, back) | a1/a2 4 / 3 | u_axis |", "|---" * 10 + "|"]
    for e in details:
        start = e["start"].get("a3", "")
        if e["failure"]:
            lines.append(f"| {e['choice']} | {e['level']} | none | {e['failure'][:60]} |||||||")
            continue
        stroke = ""
        if e["stroke_order_matches"] is not None:
            s = e["stroke"]
            stroke = ("yes" if e["stroke_order_matches"] else "no") + \
                " (%+.1e, %+.1e)" % (s["rigid_dz_out"], s["rigid_dz_back"])
        paper = "" if e["u_z"] is None else "%.3f" % (e["u_z"] / PAPER_UZ)
        runs = str(e["realizations"]) + (f" ({len(e['diverged'])} diverged)" if e["diverged"] else "")
        lines.append(" | ".join([
            f"| {e['choice']}", str(e["level"]), start, runs, pm(e["u_z"], e["se"], "%.2e"),
            pm(e["ratio_to_baseline"], e["ratio_se"], "%.2f", "%.2f"), paper, stroke,
            pm(e["aspect_growth"], e["aspect_growth_se"], "%.2f", "%.2f"),
            pm(e["u_axis"], e["u_axis_se"], "%+.1e")]) + " |")
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("build")
    p.add_argument("out")
    p.add_argument("--choices", nargs="*", help="names (NAME or NAME_L<level>); default: all")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--realizations", type=int, default=4)
    p.add_argument("--t-end", type=float, default=30.0, help="random runs: t = 0..T_END")
    p.add_argument("--fit-start", type=float, default=5.0, help="fit window FIT_START..T_END")
    p.add_argument("--sinusoidal-t-end", type=float, default=3.0,
                   help="sinusoidal run t = 0..T (>= 1.5: a half period after the first period)")
    p.add_argument("--level", type=int, help="run every chosen choice at this membrane level")
    p.add_argument("--table", default=str(ROOT / "docs" / "reproduction" / "atlas.csv"))
    p.add_argument("--list", action="store_true")
    p.add_argument("--analyze-only", action="store_true")
    p.add_argument("--markdown", action="store_true", help="print the table as Markdown too")
    args = p.parse_args()
    if args.list:
        for name, level, overrides in CHOICES:
            print(f"{name}_L{level}: {' '.join(overrides) or '(defaults)'}")
        return 0
    chosen = [c for c in CHOICES if not args.choices or c[0] in args.choices
              or f"{c[0]}_L{c[1]}" in args.choices]
    if args.level is not None:
        chosen = list({(n, args.level, tuple(k)): None for n, _, k in chosen})
        chosen = [(n, level, list(k)) for n, level, k in chosen]
    for level in sorted({c[1] for c in chosen}):
        if not any(c[0] == "baseline" and c[1] == level for c in chosen):
            chosen.insert(0, ("baseline", level, []))  # every ratio is to its level's baseline
    chosen.sort(key=lambda c: (c[1], c[0] != "baseline"))
    atlas = Atlas(args.build, args.out, args.realizations, args.t_end, args.fit_start,
                  args.sinusoidal_t_end)
    failures, todo = {}, []
    for name, level, keys in chosen:
        try:
            todo += atlas.runs(name, level, keys)
        except RuntimeError as e:  # no rest state: reported in the table, the others go on
            failures[(name, level)] = f"no rest state: {e}"
            print(f"{name}_L{level}: {failures[(name, level)]}", file=sys.stderr, flush=True)
    errors = {}
    if not args.analyze_only:
        todo.sort(key=lambda run: run[0])  # stable: choice order within a phase
        print(f"{len(todo)} runs to do on {args.jobs} jobs", flush=True)
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            for run_dir, error in pool.map(lambda run: atlas.execute(*run[1:]), todo):
                if error:
                    errors[run_dir] = error
                    print(f"{run_dir}: {error}", file=sys.stderr, flush=True)
    known = {(n, level) for n, level, _ in chosen}
    scored = chosen + [c for c in CHOICES if (c[0], c[1]) not in known
                       and atlas.folder(c[0], c[1]).is_dir()]
    order = [name for name, _, _ in CHOICES]
    scored.sort(key=lambda c: (c[1], c[0] != "baseline", order.index(c[0]) if c[0] in order else 0))
    rows, details = score(atlas, scored, failures)
    write_table(rows, details, args.table, atlas.window, run_code_versions(atlas.out))
    if args.markdown:
        print(markdown(details))
    for r in rows:
        print(", ".join(f"{k}={v:.3g}" if isinstance(v, float) else f"{k}={v}"
                        for k, v in r.items()))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
