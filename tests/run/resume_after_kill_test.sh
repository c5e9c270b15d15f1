#!/usr/bin/env bash
# Integration test: a run killed with SIGKILL mid-run and resumed with --resume writes a
# trajectory bitwise identical to an uninterrupted run; results do not depend on the thread count;
# a finished run resumed with a larger time.t_end equals a run started with it; other changes are refused.
# The same kill, resume and thread comparison for time.integrator = "rkc" (its stage count, four
# here, comes from the stiffest-rate estimate and travels in the checkpoint).
set -euo pipefail
capsflow="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
settings=(--quiet --set mesh.membrane_level=1 --set mesh.sphere_level=0 --set time.dt=1e-4
          --set time.t_end=0.05 --set output.trajectory_every=10 --set output.checkpoint_every=100
          --set output.snapshot_every=200 --set output.fit_window=[0.0,0.05])

OMP_NUM_THREADS=2 "$capsflow" run --out "$work/a" "${settings[@]}" > /dev/null
OMP_NUM_THREADS=1 "$capsflow" run --out "$work/b" "${settings[@]}" > /dev/null
if ! cmp -s "$work/a/trajectory.csv" "$work/b/trajectory.csv"; then
  echo "FAIL: trajectories differ between 1 and 2 OpenMP threads"; exit 1
fi

OMP_NUM_THREADS=2 "$capsflow" run --out "$work/c" "${settings[@]}" > /dev/null &
pid=$!
# Wait until rows past step 200 reached the file (a checkpoint at step 200 or later exists).
for _ in $(seq 1 1200); do
  rows=0
  if [ -f "$work/c/trajectory.csv" ]; then rows=$(wc -l < "$work/c/trajectory.csv"); fi
  if [ "$rows" -ge 23 ]; then break; fi  # provenance, header, steps 0-200
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null || { echo "FAIL: the run finished before it could be killed"; exit 1; }
wait "$pid" 2>/dev/null || true
if [ -f "$work/c/summary.json" ]; then echo "FAIL: killed run wrote a summary"; exit 1; fi

if "$capsflow" run --out "$work/c" "${settings[@]}" > /dev/null 2>&1; then
  echo "FAIL: rerun without --resume or --overwrite must refuse to touch existing results"; exit 1
fi
OMP_NUM_THREADS=2 "$capsflow" run --out "$work/c" --resume "${settings[@]}" > /dev/null
if ! cmp -s "$work/a/trajectory.csv" "$work/c/trajectory.csv"; then
  echo "FAIL: resumed trajectory differs from the uninterrupted one"
  diff "$work/a/trajectory.csv" "$work/c/trajectory.csv" | head -5
  exit 1
fi
grep -q '"resumed": true' "$work/c/summary.json" || { echo "FAIL: summary does not record the resume"; exit 1; }
# The snapshot index lists every snapshot exactly once.
count=$(grep -c '<Grid Name="membrane" GridType="Uniform"' "$work/c/snapshots.xdmf")
[ "$count" -eq 3 ] || { echo "FAIL: snapshots.xdmf lists $count snapshots, expected 3"; exit 1; }

# Extending a finished run: t_end 0.05 -> 0.08 matches an uninterrupted 0.08 run bitwise.
longer=("${settings[@]}" --set time.t_end=0.08 --set output.fit_window=[0.0,0.08])
OMP_NUM_THREADS=2 "$capsflow" run --out "$work/long" "${longer[@]}" > /dev/null
OMP_NUM_THREADS=2 "$capsflow" run --out "$work/c" --resume "${longer[@]}" > /dev/null
cmp -s "$work/long/trajectory.csv" "$work/c/trajectory.csv" ||
  { echo "FAIL: a run extended with --resume differs from one run to the longer t_end"; exit 1; }
if "$capsflow" run --out "$work/c" --resume "${longer[@]}" --set capsule.bond_number=2 > /dev/null 2>&1; then
  echo "FAIL: --resume accepted a changed physical parameter"; exit 1
fi
rkc=(--quiet --set mesh.membrane_level=1 --set mesh.sphere_level=0 --set forcing.type=none
     --set time.integrator=rkc --set time.dt=0.1 --set time.t_end=50 --set output.trajectory_every=10
     --set output.checkpoint_every=100 --set output.snapshot_every=0 --set output.fit_window=[0.0,50.0])
OMP_NUM_THREADS=2 "$capsflow" run --out "$work/rkc_a" "${rkc[@]}" > /dev/null
OMP_NUM_THREADS=1 "$capsflow" run --out "$work/rkc_b" "${rkc[@]}" > /dev/null
cmp -s "$work/rkc_a/trajectory.csv" "$work/rkc_b/trajectory.csv" ||
  { echo "FAIL: rkc trajectories differ between 1 and 2 OpenMP threads"; exit 1; }
OMP_NUM_THREADS=2 "$capsflow" run --out "$work/rkc_c" "${rkc[@]}" > /dev/null &
pid=$!
for _ in $(seq 1 1200); do
  rows=0
  if [ -f "$work/rkc_c/trajectory.csv" ]; then rows=$(wc -l < "$work/rkc_c/trajectory.csv"); fi
  if [ "$rows" -ge 22 ]; then break; fi
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null || { echo "FAIL: the rkc run finished before it could be killed"; exit 1; }
wait "$pid" 2>/dev/null || true
OMP_NUM_THREADS=2 "$capsflow" run --out "$work/rkc_c" --resume "${rkc[@]}" > /dev/null
cmp -s "$work/rkc_a/trajectory.csv" "$work/rkc_c/trajectory.csv" ||
  { echo "FAIL: the resumed rkc trajectory differs from the uninterrupted one"; exit 1; }
# forcing.within_step = "step_mean": the step means are drawn from (seed, realisation, step) and
# the samples in the checkpoint, so an extended run equals an uninterrupted one; its forcing is
# not the interpolated one's.
mean=("${settings[@]}" --set forcing.within_step=step_mean)
OMP_NUM_THREADS=2 "$capsflow" run --out "$work/mean_short" "${mean[@]}" > /dev/null
OMP_NUM_THREADS=2 "$capsflow" run --out "$work/mean_long" "${mean[@]}" --set time.t_end=0.08 \
  --set output.fit_window=[0.0,0.08] > /dev/null
OMP_NUM_THREADS=2 "$capsflow" run --out "$work/mean_short" --resume "${mean[@]}" \
  --set time.t_end=0.08 --set output.fit_window=[0.0,0.08] > /dev/null
cmp -s "$work/mean_long/trajectory.csv" "$work/mean_short/trajectory.csv" ||
  { echo "FAIL: an extended step_mean run differs from one run to the longer t_end"; exit 1; }
if cmp -s "$work/mean_long/trajectory.csv" "$work/long/trajectory.csv"; then
  echo "FAIL: forcing.within_step = step_mean changed nothing"; exit 1
fi
echo "PASS: resume after kill -9 is bitwise identical (rk2 and rkc; step-mean forcing extends bitwise); thread count does not change results; runs extend"
