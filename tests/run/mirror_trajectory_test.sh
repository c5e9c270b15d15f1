#!/usr/bin/env bash
# Integration test (symmetry): a realisation and its mirror image in x give mirrored
# trajectories. A negative amplitude flips a direction's noise series (forcing/body_acceleration.hpp),
# so forcing.amplitude = [-10, 10, 10] is the mirror image of [10, 10, 10] with the same noise; the
# capsule (mesh, springs, sphere) is symmetric under x -> -x. x columns must change sign, the
# others stay (the sphere's turn: its x component stays, y and z change sign), to round-off over
# 2,000 steps.
set -euo pipefail
capsflow="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
settings=(--quiet --set mesh.membrane_level=1 --set mesh.sphere_level=0 --set time.dt=1e-4
          --set time.t_end=0.2 --set output.trajectory_every=50 --set output.snapshot_every=0
          --set output.fit_window=[0.0,0.2] --set forcing.type=random --set capsule.axis=z
          --set run.start=reference)  # the settled (twisted) start is not mirror-symmetric
OMP_NUM_THREADS=1 "$capsflow" run --out "$work/a" "${settings[@]}" --set forcing.amplitude=[10,10,10] > /dev/null
OMP_NUM_THREADS=1 "$capsflow" run --out "$work/b" "${settings[@]}" --set forcing.amplitude=[-10,10,10] > /dev/null
PYTHONPATH="$(dirname "$0")/../../scripts" /usr/bin/python3 - "$work/a/trajectory.csv" "$work/b/trajectory.csv" <<'PY'
import sys
import numpy as np
from trajectory_csv import read_trajectory
a = read_trajectory(sys.argv[1])
b = read_trajectory(sys.argv[2])
# The sphere's turn is an axial vector: under x -> -x its y and z components change sign.
flip = {"xc", "xr", "alpha_x", "sphere_turn_y", "sphere_turn_z"}
worst, moved = 0.0, 0.0
for name in a:
    if name.startswith("major_axis") or name == "step":
        continue  # the axis vector's sign is arbitrary; step is an index
    sign = -1.0 if name in flip else 1.0
    worst = max(worst, float(np.max(np.abs(a[name] - sign * b[name]))))
moved = float(np.max(np.abs(a["xc"] - a["xc"][0])))
turned = float(np.max(np.abs(a["sphere_turn_y"])))
print(f"largest mirror mismatch {worst:.2e}, x_c moved by {moved:.2e}, the sphere turned by {turned:.2e} about y")
if turned < 1e-6:
    sys.exit("FAIL: the sphere hardly turned, so its columns' mirror check would prove nothing")
if moved < 1e-4:
    sys.exit("FAIL: the capsule hardly moved in x, so the test would prove nothing")
if worst > 1e-10:
    sys.exit("FAIL: mirrored forcing did not give a mirrored trajectory")
PY
