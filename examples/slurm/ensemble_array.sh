#!/usr/bin/env bash
# One share of a capsflow ensemble per Slurm array task, all into one folder; `capsflow analyze`
# reads every realization_NNNN/ there once all tasks are done (docs/user-guide.md, section 4).
#
#   sbatch --array=0-3 examples/slurm/ensemble_array.sh              # 4 tasks x N realisations
#   sbatch --dependency=afterok:JOBID --wrap \
#     "build/apps/capsflow analyze runs/az0 --baseline runs/null --window 5:40"
#
# Task i runs realisations i*N .. i*N+N-1; realisation k's noise depends on (run.seed, k) only,
# so the result does not depend on how the work was split. A task that is stopped (SIGTERM
# before the time limit) checkpoints; resubmitting the same array resumes it. ensemble.json lists
# the last task's realisations only; analyze reads every realization_NNNN/ folder. Every task
# starts from the settled capsule, read from the rest-state cache ($CAPSFLOW_CACHE_DIR, else
# ~/.cache/capsflow: on a shared file system the first task to need it computes it, in seconds).
#SBATCH --job-name=capsflow-ensemble
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --signal=TERM@120
set -euo pipefail

N="${N:-4}"                                        # realisations per task
CAPSFLOW="${CAPSFLOW:-build/apps/capsflow}"
CONFIG="${CONFIG:-examples/fig2a_az0.toml}"
OUT="${OUT:-runs/az0}"                             # shared by every task of the array
INITIAL_STATE="${INITIAL_STATE:-}"                 # "": the settled capsule (run.start, cached)
T_END="${T_END:-40}"
WINDOW="${WINDOW:-[5,40]}"                         # output.fit_window, inside [0, T_END]
task="${SLURM_ARRAY_TASK_ID:?run this script with sbatch --array}"

export OMP_NUM_THREADS=1
exec "$CAPSFLOW" ensemble "$CONFIG" --first $((task * N)) -n "$N" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$OUT" --quiet \
  --set mesh.membrane_level=2 --set mesh.sphere_level=1 --set time.dt=5e-4 \
  --set output.snapshot_every=0 --set run.initial_state="$INITIAL_STATE" \
  --set time.t_end="$T_END" --set "output.fit_window=$WINDOW"
