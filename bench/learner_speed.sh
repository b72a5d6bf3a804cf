#!/usr/bin/env bash
# Training speed of every learner on pendulum_gym (single-threaded), with the settings of
# the reference figures in docs/performance.md: SAC 10,000 steps, batch 100, 64-64, one gradient step
# per env step; TD3 20,000 steps with evaluations. Prints wall time, steps/s and where the
# time went (summary.json's time_split_s). Usage: bench/learner_speed.sh [build/rlx]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rlx=${1:-$root/build/rlx}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # name scenario args...
  local name=$1 scenario=$2
  shift 2
  "$rlx" train "$root/scenarios/$scenario" --seed 0 --out "$out/$name" "$@" >/dev/null 2>&1
  /usr/bin/python3 - "$out/$name/seed0/summary.json" "$name" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
t = s["time_split_s"]
print(f'{sys.argv[2]:<26} {s["steps"]:>7} steps {s["wall_s"]:7.2f} s {s["steps_per_s"]:9.0f} steps/s'
      f'  act {t["act"]:.2f} s  env {t["env"]:.2f} s  update {t["update"]:.2f} s  eval {t["eval"]:.2f} s'
      f'  final eval {s["final_eval"]["mean_return"]:.1f}')
PY
}
run sac_10k_b100 pendulum/gym_sac.yaml --set train.steps=10000 --set learner.batch_size=100 \
  --set train.eval.every=0 --set train.eval.episodes=1
run td3_20k_evals pendulum/gym_td3.yaml --set train.steps=20000 --set learner.batch_size=100
run ddpg_20k pendulum/gym.yaml --set learner.type=ddpg --set "learner.hidden=[64, 64]" \
  --set train.steps=20000 --set learner.batch_size=100
run ppo_200k_4envs pendulum/gym_ppo.yaml --set train.steps=200000
run a2c_100k pendulum/gym.yaml --set learner.type=a2c --set train.steps=100000
run sac_cartpole_10k cartpole/balance.yaml --set learner.type=sac --set train.steps=10000
run dqn_zoo_50k cartpole/gym_dqn.yaml
run q_learning_50k cartpole/gym_q_learning.yaml
run sarsa_50k cartpole/gym_q_learning.yaml --set learner.type=sarsa
run td_rbf_300ep pendulum/swingup_td_rbf.yaml
run lspi_20k pendulum/balance_lspi.yaml
run dqn_continuous_20k meur/lateral_dqn.yaml
run reinforce_1M pendulum/gym_reinforce.yaml
