#!/bin/bash
# One shard of an rlx sweep per array task (rlx reads SLURM_ARRAY_TASK_ID / _COUNT / _MIN as
# --shard K/N). Submit with scripts/slurm/submit.sh, which sets GRID, OUT, RLX and RLX_ARGS.
#
# At the time limit Slurm sends SIGTERM two minutes early (--signal=B:TERM@120, to this
# script), which forwards it to rlx: the running trials checkpoint and rlx exits 143. The
# task then requeues itself and, started again, continues its shard (--resume), so the
# merged results equal those of a run never stopped. For a real cluster, change
# --partition, --time and --cpus-per-task, and load rlx's environment (module load ...).
#SBATCH --job-name=rlx-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --signal=B:TERM@120
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=slurm-%A_%a.out
set -uo pipefail
: "${GRID:?GRID: the grid file}" "${OUT:?OUT: the output directory of the sweep}"
RLX=${RLX:-rlx}
shard_dir="$OUT/shard-$SLURM_ARRAY_TASK_ID"
# shellcheck disable=SC2086 # RLX_ARGS is a list of extra options, e.g. --set train.steps=1000
"$RLX" sweep "$GRID" ${RLX_ARGS:-} --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$shard_dir" --resume &
pid=$!
trap 'kill -TERM "$pid" 2>/dev/null' TERM
wait "$pid"
rc=$?
# A trapped signal ends the first wait early: wait for rlx to finish checkpointing.
if kill -0 "$pid" 2>/dev/null; then
  wait "$pid"
  rc=$?
fi
if [ "$rc" -eq 143 ]; then
  echo "rlx-sweep: stopped by SIGTERM, checkpointed; requeueing task $SLURM_ARRAY_TASK_ID"
  scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
fi
exit "$rc"
