#!/usr/bin/env bash
# Sweep scaling: the same 8 equal trials (DDPG on pendulum_gym, fixed 200-step episodes, so
# every trial does the same work) with --jobs 1 and --jobs 2 (or the counts given), whole
# command wall time, and the speed-up. Run it on an otherwise idle machine.
# Usage: bench/sweep_speedup.sh [build/rlx] [jobs...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rlx=${1:-$root/build/rlx}
shift || true
jobs=("$@")
[ ${#jobs[@]} -gt 0 ] || jobs=(1 2)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cat >"$out/grid.yaml" <<YAML
name: speedup
base: $root/scenarios/pendulum/gym.yaml
set:
  learner.type: ddpg
  learner.hidden: [64, 64]
  learner.batch_size: 100
  train.steps: 8000
  train.eval: {every: 0, episodes: 1}
seeds: 8
metrics: [eval.mean_return]
YAML
base=""
for j in "${jobs[@]}"; do
  t0=$(date +%s.%N)
  "$rlx" sweep "$out/grid.yaml" --jobs "$j" --out "$out/j$j" >/dev/null 2>&1
  t1=$(date +%s.%N)
  wall=$(awk "BEGIN { print $t1 - $t0 }")
  [ -n "$base" ] || base=$wall
  cmp -s "$out/j${jobs[0]}/results.csv" "$out/j$j/results.csv" && same=yes || same=NO
  printf 'jobs %-3s %7.2f s  speed-up %.2fx  results.csv identical to jobs %s: %s\n' \
    "$j" "$wall" "$(awk "BEGIN { print $base / $wall }")" "${jobs[0]}" "$same"
done
