#!/usr/bin/env bash
# Submits an rlx sweep to Slurm: an array of TASKS shards, then the merge once all succeed.
# Prints the two job ids. Usage:
#   scripts/slurm/submit.sh GRID OUT TASKS [sbatch options...]
# e.g. scripts/slurm/submit.sh scenarios/meur/table_4_1.yaml runs/t41 8 --partition=cpu
# Environment: RLX (default: rlx on PATH), RLX_ARGS (extra rlx sweep options, e.g.
# "--set train.steps=2000"). Results: OUT/merged/{results.csv,table.csv,table.md}.
set -euo pipefail
[ $# -ge 3 ] || { sed -n 2,7p "$0" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
grid=$(realpath "$1") out=$(realpath -m "$2") tasks=$3
shift 3
mkdir -p "$out"
export GRID=$grid OUT=$out RLX=${RLX:-rlx} RLX_ARGS=${RLX_ARGS:-}
array=$(sbatch --parsable --chdir="$out" --array=0-$((tasks - 1)) --export=ALL "$@" \
  "$here/sweep_array.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable --chdir="$out" --dependency=afterok:"$array" --export=ALL "$@" \
  "$here/merge.sbatch")
echo "array job $array ($tasks tasks), merge job $merge -> $out/merged"
