#!/usr/bin/env bash
# `make demo`: the migration itself, on a coarse mesh, in a few minutes on 2 cores.
#   1. the settled capsule of examples/demo.toml: every run starts from it (run.start =
#      "settled", the twisted rest state that unforced runs settle to, computed once into a cache);
#   2. four realisations of horizontal random forcing from it, and the unforced baseline;
#   3. u_z with its standard error, relative to the baseline, and whether it lies at least three
#      standard errors below zero;
#   4. Fig. 1b-c of the ensemble (PNG) and the surfaces for ParaView.
# Usage: scripts/demo.sh BUILD_DIR (output in BUILD_DIR/demo)
set -euo pipefail
build="$(realpath "${1:-build}")"
here="$(realpath "$(dirname "$0")")"
root="$(realpath "$here/..")"
capsflow="$build/apps/capsflow"
python=/usr/bin/python3
if [[ ! -x "$capsflow" ]]; then
  echo "demo: $capsflow not found; build first (make build)" >&2
  exit 1
fi
if ! PYTHONPATH="$build/python" "$python" -c "import capsflow" 2> /dev/null; then
  echo "demo: the capsflow Python module is not built in $build/python (needs pybind11-dev)" >&2
  exit 1
fi
out="$build/demo"
rm -rf "$out"
mkdir -p "$out"
config="$root/examples/demo.toml"
export OMP_NUM_THREADS=1

export CAPSFLOW_CACHE_DIR="$out/cache"
echo "== 1. The settled capsule (a1/a2 = 3, Bo = 1, 162 membrane nodes), the runs' start:"
"$capsflow" run "$config" --dry-run | head -1
start=(--quiet)

echo
echo "== 2. Four realisations of horizontal random forcing (A_x = A_y = 10, A_z = 0) and the"
echo "      unforced baseline, t = 0..20 (two at a time; about 2-3 minutes)"
"$capsflow" run "$config" --out "$out/baseline" --set forcing.type=none "${start[@]}" &
baseline=$!
"$capsflow" ensemble "$config" --realizations 4 --jobs 2 --out "$out/ensemble" "${start[@]}"
wait "$baseline"

echo
echo "== 3. Migration velocity over t = 4..20, relative to the baseline"
"$capsflow" analyze "$out/ensemble" --baseline "$out/baseline" --window 4:20 --json \
  > "$out/analysis.json"
"$python" - "$out/analysis.json" << 'PY'
import json, sys
a = json.load(open(sys.argv[1]))
z = a["statistics"]["u_z"]
mean, se, n = z["mean"], z["standard_error"], z["n"]
print(f"u_z = {mean:.3e} +- {se:.1e} (mean +- standard error of {n} realisations;")
print(f"      baseline drift {a['baseline_velocity'][2]:.1e} subtracted)")
for r in a["realizations"]:
    print(f"      {r['directory']}: u_z = {r['velocity'][2]:.3e}")
if mean + 3 * se < 0:
    print(f"The capsule migrates downward: u_z lies {-mean / se:.1f} standard errors below zero.")
else:
    print(f"NOT shown: u_z lies only {-mean / se:.1f} standard errors below zero.")
    sys.exit(1)
PY
echo "This is the level-2 mesh: the migration falls by a fifth to a quarter per mesh refinement"
echo "and is far below the paper's; docs/reproduction.md gives the level-2 to 4 values."

echo
echo "== 4. Figures and surfaces"
if PYTHONPATH="$build/python:$root/python" "$python" -m capsflow_plots fig1 "$out/ensemble" \
  --window 4:20 --out "$out/fig1" > /dev/null; then
  ls "$out"/fig1*.png | sed 's/^/  /'
else
  echo "  (plots skipped: see the error above)"
fi
echo "  ParaView: paraview $out/ensemble/realization_0000/snapshots.xdmf"
echo
echo "Next: docs/user-guide.md (settled states, baselines, antithetic pairs, ensembles, mesh"
echo "ladders with 'capsflow converge'), docs/reference/ (every key, command and file)."
