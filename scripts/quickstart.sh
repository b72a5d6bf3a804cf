#!/usr/bin/env bash
# Quick start: installs what is missing, builds, and runs the main job end to end: trains SAC
# on the Gymnasium pendulum (3 seeds, about 30 s on 2 cores), simulates the trained policy and
# LQR from the same hanging start, plots the learning curve and both trajectories, writes the
# HTML report and exports the policy to C. Everything lands in out/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
rlx="$root/build/rlx"
scenario="$root/scenarios/pendulum/gym_sac.yaml"
out="$root/out"
# --resume: a second run of this script finds the trials finished and goes straight on.
"$rlx" train "$scenario" --out "$out/sac" --resume
"$rlx" simulate "$scenario" --policy "$out/sac/seed0/checkpoint.safetensors" --policy lqr \
  --set env.init.theta=pi --set env.init.omega=0 --out "$out/sac/sim"
"$rlx" plot curves "$out/sac" --out "$out/sac_curve.svg"
"$rlx" plot trajectory "$out/sac/sim/seed0.csv" "$out/sac/sim/lqr.csv" --out "$out/swingup.svg"
"$rlx" report "$out/sac"
"$rlx" export "$out/sac/seed0/checkpoint.safetensors" --out "$out/deploy"
echo "quickstart: open $out/sac/report.html; the C policy is in $out/deploy/"
