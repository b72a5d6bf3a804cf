#!/usr/bin/env bash
# Quick start: installs what is missing, builds, and runs the default scenario end to end
# (the cart-pole balanced by LQR from 0.1 rad, trajectory written to out/balance_lqr.csv).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
"$root/build/rlx" validate "$root/scenarios/cartpole/balance.yaml"
"$root/build/rlx" simulate "$root/scenarios/cartpole/balance.yaml" --policy lqr \
  --set env.init.theta=0.1 --out "$root/out/balance_lqr.csv"
