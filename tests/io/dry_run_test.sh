#!/usr/bin/env bash
# `run --dry-run` and `sweep --dry-run` check what the run checks before it starts: an open
# one-triangle membrane_file, a spring band that holds no node and a missing run.initial_state are
# refused with the run's message, a non-zero exit and nothing written.
set -euo pipefail
capsflow="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > open.off
printf '[mesh]\nmembrane_file = "open.off"\n' > open.toml

refused() {  # refused NAME COMMAND...: must exit non-zero; its stderr goes to NAME.err
  local name=$1
  shift
  if "$@" > "$name.out" 2> "$name.err"; then
    echo "FAIL: $name was accepted:"
    cat "$name.out"
    exit 1
  fi
}

refused run "$capsflow" run open.toml --out run --quiet
refused dry "$capsflow" run open.toml --out dry --dry-run
grep -q "open.off" run.err || { echo "FAIL: the run does not name the mesh file:"; cat run.err; exit 1; }
cmp run.err dry.err || { echo "FAIL: --dry-run's message differs from the run's"; exit 1; }
[ ! -e dry ] || { echo "FAIL: --dry-run wrote dry/"; exit 1; }
[ ! -s dry.out ] || { echo "FAIL: --dry-run printed a configuration it refuses"; exit 1; }

printf 'base = "open.toml"\nout = "sweep"\n[parameters]\n"capsule.bond_number" = [1.0]\n' > sweep.toml
refused sweep "$capsflow" sweep sweep.toml --dry-run
grep -q "open.off" sweep.err || { echo "FAIL: sweep --dry-run:"; cat sweep.err; exit 1; }
[ ! -e sweep ] || { echo "FAIL: sweep --dry-run wrote sweep/"; exit 1; }

refused state "$capsflow" run --set run.initial_state=missing.h5 --out state --dry-run
grep -q "run.initial_state" state.err || { echo "FAIL: missing initial state:"; cat state.err; exit 1; }
[ ! -e state ] || { echo "FAIL: --dry-run wrote state/"; exit 1; }

# a spring band between the nodes of a tetrahedron (x = +-1 only) would leave the sphere free
printf 'OFF\n4 4 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n' > tet.off
printf '[mesh]\nmembrane_file = "tet.off"\n[capsule]\naxis = "x"\nspring_band = 0.01\n' > band.toml
refused band "$capsflow" run band.toml --out band --dry-run
grep -q "capsule.spring_band with mesh.membrane_file = \"tet.off\": .* holds no membrane node" band.err ||
  { echo "FAIL: an empty spring band:"; cat band.err; exit 1; }
[ ! -e band ] || { echo "FAIL: --dry-run wrote band/"; exit 1; }

"$capsflow" run --out ok --dry-run > ok.toml || { echo "FAIL: the built-in default is refused"; exit 1; }
grep -q "^membrane_level = " ok.toml || { echo "FAIL: no resolved configuration printed"; exit 1; }
[ ! -e ok ] || { echo "FAIL: --dry-run wrote ok/"; exit 1; }

# The start: a settled start names its cache file and says it would compute it, computing nothing.
export CAPSFLOW_CACHE_DIR="$work/cache"
"$capsflow" run --out ok --dry-run > settled.toml
grep -q "^# start: settled, the held rest state in $work/cache/rest-state-.*(not cached yet" settled.toml ||
  { echo "FAIL: --dry-run does not say how the run starts:"; head -2 settled.toml; exit 1; }
[ ! -e "$work/cache" ] || { echo "FAIL: --dry-run computed the rest state"; exit 1; }
"$capsflow" run --out ok --dry-run --set run.start=reference | grep -q "^# start: the reference shape" ||
  { echo "FAIL: --dry-run with run.start = reference"; exit 1; }
printf '[mesh]\nmembrane_level = 1\nsphere_level = 0\n' > point.toml
printf 'base = "point.toml"\nout = "swept"\n[parameters]\n"capsule.bond_number" = [1.0, 2.0]\n' > points.toml
"$capsflow" sweep points.toml --dry-run > points.out 2> points.err || { echo "FAIL: sweep --dry-run"; cat points.err; exit 1; }
[ "$(grep -c "start: settled, the held rest state in $work/cache/rest-state-.*(not cached yet" points.out)" -eq 2 ] ||
  { echo "FAIL: sweep --dry-run does not give each point's start:"; cat points.out; exit 1; }
[ ! -e "$work/cache" ] && [ ! -e swept ] || { echo "FAIL: sweep --dry-run computed or wrote"; exit 1; }
echo "dry-run checks: ok"
