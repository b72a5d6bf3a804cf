#!/bin/bash
# Joins the shards of scripts/slurm/sweep_array.sbatch into OUT/merged (results.csv, tables);
# submitted by scripts/slurm/submit.sh with --dependency=afterok on the array job.
#SBATCH --job-name=rlx-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=slurm-%j-merge.out
set -euo pipefail
: "${OUT:?OUT: the output directory of the sweep}"
RLX=${RLX:-rlx}
exec "$RLX" merge "$OUT"/shard-* --out "$OUT/merged"
