#!/usr/bin/env bash
# Integration test: `capsflow converge` on the smallest ladder (membrane levels 1-2, 2 realisations,
# short runs). Checks that every output exists, that the table's per-level values are the means of
# the runs' own summary.json velocities, that paired differences pair the same realisations, that
# the forced runs start from their level's settled state, that a rerun skips every finished run
# and reproduces the table, and that `capsflow analyze` beside the ladder reports both errors and
# the migration table `capsflow theory --fit` reads (the same as scripts/migration_table.py's).
set -euo pipefail
capsflow="$1"
source_dir="$2"
python=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$(dirname "$0")/tiny_ensemble.toml" "$work/tiny.toml"
ladder=(--levels 1,2 --realizations 2 --jobs 2 --settle-time 0.5 --out "$work/ladder"
        --set time.t_end=0.2 --set 'output.fit_window=[0.05,0.2]' --set 'forcing.amplitude=[10,10,0]'
        --set capsule.axis=x --set output.trajectory_every=10 --set output.checkpoint_every=100)
export OMP_NUM_THREADS=1
"$capsflow" converge "$work/tiny.toml" "${ladder[@]}" > "$work/first.txt" 2> "$work/first.err"
for f in convergence.csv convergence.json level_1/ensemble.json level_2/ensemble.json \
         level_1/settle/realization_0000/checkpoint.h5 level_2/settle/realization_0000/checkpoint.h5 \
         level_2/realization_0001/summary.json; do
  [ -f "$work/ladder/$f" ] || { echo "FAIL: no $f"; cat "$work/first.txt" "$work/first.err"; exit 1; }
done
grep -q "observed order\|no observed order" "$work/first.txt" || { echo "FAIL: no summary"; exit 1; }

"$python" - "$work/ladder" <<'EOF'
import csv, json, math, pathlib, sys, tomllib
ladder = pathlib.Path(sys.argv[1])
table = json.loads((ladder / "convergence.json").read_text())
rows = list(csv.DictReader(open(ladder / "convergence.csv")))
assert [r["level"] for r in rows] == ["1", "2"], rows
assert table["realizations"] == ["realization_0000", "realization_0001"], table["realizations"]
per_level = []
for level, row in zip(table["levels"], rows):
    runs = [ladder / level["directory"] / k for k in table["realizations"]]
    u = [json.loads((r / "summary.json").read_text())["migration_velocity"][2] for r in runs]
    for r in runs:
        config = tomllib.loads((r / "config.toml").read_text())
        assert config["mesh"]["membrane_level"] == level["level"], config["mesh"]
        assert config["run"]["initial_state"].endswith(f"level_{level['level']}/settle/realization_0000/checkpoint.h5")
    mean = sum(u) / len(u)
    assert math.isclose(level["u_z"], mean, rel_tol=1e-12, abs_tol=1e-15), (level["u_z"], mean)
    assert math.isclose(float(row["u_z"]), mean, rel_tol=1e-9), (row["u_z"], mean)
    assert all(math.isclose(a, b, rel_tol=1e-12) for a, b in zip(level["values"], u))
    assert level["statistical_error"] > 0 and level["discretisation_error"] > 0
    per_level.append(u)
d = [b - a for a, b in zip(*per_level)]
step = table["paired_differences"][0]
assert math.isclose(step["mean"], sum(d) / 2, rel_tol=1e-12), (step, d)
assert math.isclose(step["standard_error"], abs(d[0] - d[1]) / 2, rel_tol=1e-9), (step, d)
r = table["richardson"]
assert "observed_order" not in r and r["order_range"] == [0.5, 3.0], r
assert r["lower"] <= r["limit"] <= r["upper"], r
EOF

# A rerun runs nothing and writes the same table.
cp "$work/ladder/convergence.json" "$work/expected.json"
stamp=$(stat -c %y "$work/ladder/level_2/realization_0000/trajectory.csv")
"$capsflow" converge "$work/tiny.toml" "${ladder[@]}" > "$work/second.txt" 2> "$work/second.err"
grep -q "level 1 settled state: skipped" "$work/second.err" || { echo "FAIL: settling rerun"; cat "$work/second.err"; exit 1; }
[ "$(grep -c ": skipped" "$work/second.err")" -eq 6 ] || { echo "FAIL: not every run skipped"; cat "$work/second.err"; exit 1; }
[ "$(stat -c %y "$work/ladder/level_2/realization_0000/trajectory.csv")" = "$stamp" ] ||
  { echo "FAIL: a finished run was touched"; exit 1; }
cmp -s "$work/ladder/convergence.json" "$work/expected.json" || { echo "FAIL: rerun changed the table"; exit 1; }

# analyze beside the ladder: both errors, and the migration table theory --fit reads.
"$capsflow" analyze "$work/ladder/level_2" --window 0.05:0.2 > "$work/analyze.txt"
grep -q "discretisation error" "$work/analyze.txt" || { echo "FAIL: analyze: no discretisation error"; exit 1; }
"$python" - "$work/ladder" <<'EOF'
import json, math, pathlib, sys
ladder = pathlib.Path(sys.argv[1])
a = json.loads((ladder / "level_2" / "analysis.json").read_text())
table = json.loads((ladder / "convergence.json").read_text())
assert math.isclose(a["discretisation_error"], table["levels"][1]["discretisation_error"], rel_tol=1e-9), a
assert math.isclose(a["statistical_error"], table["levels"][1]["statistical_error"], rel_tol=1e-12), a
assert a["discretisation"]["membrane_level"] == 2, a["discretisation"]
EOF
"$python" "$source_dir/scripts/migration_table.py" "$work/ladder/level_2" --window 0.05:0.2 --out "$work/python_table.csv" > /dev/null
"$python" - "$work/ladder/level_2/migration_table.csv" "$work/python_table.csv" <<'EOF'
import csv, math, sys
cpp, py = (list(csv.DictReader(open(p))) for p in sys.argv[1:3])
assert len(cpp) == len(py) == 2, (cpp, py)
for a, b in zip(cpp, py):
    assert a["A"] == b["A"] and a["tau"] == b["tau"], (a, b)
    assert math.isclose(float(a["u_z"]), float(b["u_z"]), rel_tol=1e-8), (a, b)
EOF
"$capsflow" theory --fit "$work/ladder/level_2" > "$work/fit.txt" ||
  { echo "FAIL: theory --fit cannot read the analysed folder"; cat "$work/fit.txt"; exit 1; }
if "$python" -c "import matplotlib" 2> /dev/null; then
  PYTHONPATH="$source_dir/python" "$python" -m capsflow_plots convergence "$work/ladder" > /dev/null
  [ -s "$work/ladder/convergence.png" ] || { echo "FAIL: no convergence.png"; exit 1; }
fi

# --settle-from: each level's settling run starts from the given state; bad patterns are refused.
settled="$work/ladder/level_{level}/settle/realization_0000/checkpoint.h5"
"$capsflow" converge "$work/tiny.toml" --levels 1,2 -n 1 --jobs 2 --settle-time 0.1 --quiet \
  --out "$work/from" --settle-from "$settled" --set time.t_end=0.1 --set 'output.fit_window=[0,0.1]' \
  --set capsule.axis=x > /dev/null 2> "$work/from.err" || { echo "FAIL: --settle-from"; cat "$work/from.err"; exit 1; }
"$python" - "$work" <<'EOF'
import pathlib, sys, tomllib
work = pathlib.Path(sys.argv[1])
for level in (1, 2):
    start = tomllib.loads((work / f"from/level_{level}/settle/realization_0000/config.toml").read_text())["run"]["initial_state"]
    assert start == str(work / f"ladder/level_{level}/settle/realization_0000/checkpoint.h5"), start
EOF
for bad in "$work/nowhere_{level}.h5" "$work/ladder/level_1/settle/realization_0000/checkpoint.h5"; do
  if "$capsflow" converge "$work/tiny.toml" --levels 1,2 --out "$work/bad" --settle-from "$bad" \
       > /dev/null 2> "$work/bad.err"; then
    echo "FAIL: --settle-from $bad accepted"; exit 1
  fi
  grep -q -- "--settle-from" "$work/bad.err" || { echo "FAIL: message"; cat "$work/bad.err"; exit 1; }
  [ ! -e "$work/bad/level_1/settle" ] || { echo "FAIL: a refused ladder wrote runs"; exit 1; }
done
# A ladder of isotropic meshes: each level settles its own capsule, so nothing needs nested levels.
iso=(--levels 1,2 --realizations 2 --jobs 2 --settle-time 0.5 --out "$work/iso"
     --set time.t_end=0.2 --set 'output.fit_window=[0.05,0.2]' --set 'forcing.amplitude=[10,10,0]'
     --set capsule.axis=x --set 'mesh.membrane_mesh="isotropic"')
"$capsflow" converge "$work/tiny.toml" "${iso[@]}" > /dev/null 2> "$work/iso.err" ||
  { echo "FAIL: isotropic ladder"; cat "$work/iso.err"; exit 1; }
"$python" - "$work/iso" <<'EOF'
import json, pathlib, sys, tomllib
ladder = pathlib.Path(sys.argv[1])
table = json.loads((ladder / "convergence.json").read_text())
assert [level["level"] for level in table["levels"]] == [1, 2], table["levels"]
for level in (1, 2):
    config = tomllib.loads((ladder / f"level_{level}/realization_0001/config.toml").read_text())
    assert config["mesh"]["membrane_mesh"] == "isotropic", config["mesh"]
EOF
echo "PASS: converge ladder consistent with its runs, resumable, analysable"
