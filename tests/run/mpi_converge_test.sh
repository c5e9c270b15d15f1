#!/usr/bin/env bash
# Integration test (CAPSFLOW_ENABLE_MPI builds only): `mpirun -np 2 capsflow converge` on the
# smallest ladder settles each level once, runs every realisation at every level, and writes the
# table of a single-process ladder: the same per-level values and paired differences, bitwise.
set -euo pipefail
mpiexec="$1"
capsflow="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$(dirname "$0")/tiny_ensemble.toml" "$work/tiny.toml"
ladder=(--levels 1,2 --realizations 3 --jobs 1 --settle-time 0.2 --quiet
        --set time.t_end=0.1 --set 'output.fit_window=[0.02,0.1]' --set 'forcing.amplitude=[10,10,0]'
        --set capsule.axis=x --set output.trajectory_every=10)
export OMP_NUM_THREADS=1
"$capsflow" converge "$work/tiny.toml" "${ladder[@]}" --out "$work/serial" > /dev/null
# Root in containers and CI: OpenMPI refuses root without these; 2 ranks may exceed the slots.
"$mpiexec" --allow-run-as-root --oversubscribe -np 2 \
  "$capsflow" converge "$work/tiny.toml" "${ladder[@]}" --out "$work/mpi" > /dev/null
for f in level_1/settle/realization_0000 level_2/settle/realization_0000 \
         level_1/realization_0000 level_1/realization_0002 level_2/realization_0001; do
  cmp -s <(grep -v '^#' "$work/serial/$f/trajectory.csv") <(grep -v '^#' "$work/mpi/$f/trajectory.csv") ||
    { echo "FAIL: $f differs between 1 process and 2 MPI ranks"; exit 1; }
done
/usr/bin/python3 - "$work/serial/convergence.json" "$work/mpi/convergence.json" <<'PY'
import json, sys
serial, mpi = (json.load(open(p)) for p in sys.argv[1:3])
assert serial["realizations"] == mpi["realizations"] == [
    "realization_0000", "realization_0001", "realization_0002"], mpi["realizations"]
assert serial["levels"] == mpi["levels"], (serial["levels"], mpi["levels"])
assert serial["paired_differences"] == mpi["paired_differences"]
PY
echo "PASS: an MPI ladder is the single-process ladder"
