#!/bin/sh
# The horizontal drift along the long axis, split into the part even in the noise (a systematic
# glide) and the part odd in it (the random walk of the horizontal response): the atlas's
# baseline realisations 0-3 (PLUS, amplitude [10, 10, 0]) beside the same noise with both
# horizontal amplitudes negated (MINUS). Needs the atlas's baseline runs:
#   scripts/reproduce_atlas.py build runs/atlas --choices baseline
# Usage: docs/notes/axis-drift/run.sh BUILD ATLAS OUT
set -eu
build=$1 atlas=$2 out=$3
base=$atlas/baseline_L2
OMP_NUM_THREADS=1 "$build/apps/capsflow" ensemble examples/fig2a_az0.toml --realizations 4 \
  --jobs 1 --out "$out/minus" \
  --set mesh.membrane_level=2 --set mesh.sphere_level=1 --set capsule.axis=x \
  --set capsule.aspect_ratio=3 --set solver.volume_correction=true --set time.dt=5e-4 \
  --set output.snapshot_every=0 --set output.checkpoint_every=4000 \
  --set "run.initial_state=$(realpath "$base/rest_a3.h5")" --set time.t_end=30 \
  --set 'output.fit_window=[5,30]' --set 'forcing.amplitude=[-10,-10,0]'
/usr/bin/python3 scripts/antithetic_pairs.py "$base/az0_a3" "$out/minus" --window 5:30 \
  --baseline "$base/null_a3" --json > "$out/pairs.json"
/usr/bin/python3 scripts/antithetic_pairs.py "$base/az0_a3" "$out/minus" --window 5:30 \
  --baseline "$base/null_a3"
