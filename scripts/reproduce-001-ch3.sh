#!/usr/bin/env bash
# 001 chapter 3 (the cart-pole, Figs. 3.2-3.9) end to end: every grid of scenarios/cartpole/
# fig_3_*.yaml, then its plots, then the test-start trajectories of Figs. 3.6-3.9 for every
# seed of fig_3_6_9. About 1 h 30 min on 2 idle cores (docs/reproductions.md, "Cost of each
# grid"). Usage: scripts/reproduce-001-ch3.sh [OUT] (default sweeps/001-ch3); a grid whose
# results.csv exists is skipped, so an interrupted run continues where it stopped.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rlx=${RLX:-$root/build/rlx}
out=${1:-sweeps/001-ch3}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}
[ -x "$rlx" ] || { echo "reproduce-001-ch3: no rlx binary at $rlx (run scripts/build.sh)" >&2; exit 2; }
mkdir -p "$out/plots" "$out/sim"

for g in fig_3_2 fig_3_3 fig_3_4 fig_3_5 fig_3_6_9; do
  if [ -f "$out/$g/results.csv" ]; then
    echo "$g: done already ($out/$g/results.csv)"
  elif [ -d "$out/$g" ]; then
    "$rlx" sweep "$root/scenarios/cartpole/$g.yaml" --jobs "$jobs" --out "$out/$g" --resume
  else
    "$rlx" sweep "$root/scenarios/cartpole/$g.yaml" --jobs "$jobs" --out "$out/$g"
  fi
done

# Learning curves of the five-algorithm figures; one sweep-table plot per reported metric.
"$rlx" plot curves "$out/fig_3_2" --out "$out/plots/fig_3_2_curves" --title "001 Fig. 3.2: reward (3.6)"
"$rlx" plot curves "$out/fig_3_3" --out "$out/plots/fig_3_3_curves" --title "001 Fig. 3.3: reward (3.7)"
"$rlx" plot table "$out/fig_3_4/table.csv" --metric train.steps_to_threshold \
  --out "$out/plots/fig_3_4_steps"
"$rlx" plot table "$out/fig_3_5/table.csv" --metric final_rms --out "$out/plots/fig_3_5_final_rms"

# Figs. 3.6-3.9: the thesis's test (x = -0.5 m hanging, xd = 0.5 m upright), clean, with
# encoders, and pushed at t = 6 s, for each trained seed.
sc=$root/scenarios/cartpole/swingup.yaml
start=(--set env.init.x=-0.5 --set env.init.theta=pi --set env.goals.xd=0.5 --set env.goals.od=1)
summary=$out/sim/summary.txt  # each simulate's control metrics table
: >"$summary"
enc='env.sensors=[{type: encoder, variable: theta, resolution: 2*pi/4096, velocity: omega}, {type: encoder, variable: x, resolution: 1.0e-4, velocity: v}]'
for ck in "$out"/fig_3_6_9/trials/*/seed*/checkpoint.safetensors; do
  s=$(basename "$(dirname "$ck")")
  "$rlx" -q simulate "$sc" --policy "$ck" "${start[@]}" --out "$out/sim/${s}_clean.csv" >>"$summary"
  "$rlx" -q simulate "$sc" --policy "$ck" "${start[@]}" --set "$enc" \
    --out "$out/sim/${s}_encoders.csv" >>"$summary"
  for p in 2 8; do
    "$rlx" -q simulate "$sc" --policy "$ck" "${start[@]}" \
      --set "env.disturbances=[{type: impulse, variable: omega, at: 6, value: $p}]" \
      --out "$out/sim/${s}_push$p.csv" >>"$summary"
  done
  "$rlx" plot trajectory "$out/sim/${s}_clean.csv" "$out/sim/${s}_encoders.csv" \
    --label "no quantisation" --label encoders --vars x,theta,u --scenario "$sc" \
    --out "$out/plots/fig_3_6_7_$s" --title "001 Figs. 3.6 / 3.7, $s"
  "$rlx" plot trajectory "$out/sim/${s}_push2.csv" "$out/sim/${s}_push8.csv" \
    --label "push 2 rad/s" --label "push 8 rad/s" --vars x,theta,u --scenario "$sc" \
    --out "$out/plots/fig_3_9_$s" --title "001 Fig. 3.9, $s"
done
echo "reproduce-001-ch3: tables in $out/fig_3_*/table.md, plots in $out/plots," \
  "trajectories and their metrics in $out/sim"
