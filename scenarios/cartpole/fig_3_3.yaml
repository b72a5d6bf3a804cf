# 001 Fig. 3.3: the same five algorithms (SB3 defaults) on the swing-up-only reward (3.7),
# r_theta = 1 - |theta|/pi, 1e5 env steps, "3 trainings, best shown". Thesis: DDPG, PPO, SAC
# and TD3 improve significantly; A2C never improves; TD3 not in every trial; DDPG, PPO and
# SAC consistently. The table keeps all three seeds (mean, ci95, min, max) and reports the
# best training beside them (table.best: the seed with the highest final evaluation).
# Run: rlx sweep scenarios/cartpole/fig_3_3.yaml --jobs 2 --out sweeps/fig_3_3
name: fig-3-3
description: 001 Fig. 3.3, five algorithms on the swing-up-only reward (3.7), best of 3
base: swingup_only.yaml
set:
  train.steps: 100000
  train.eval: {every: 10000, episodes: 10}
grid:
  learner.type: [a2c, ddpg, ppo, sac, td3]
seeds: 3
metrics:
  - eval.mean_return
  - best_eval.mean_return
  - train.wall_s
table:
  rows: learner.type
  best: {by: eval.mean_return, pick: max}
