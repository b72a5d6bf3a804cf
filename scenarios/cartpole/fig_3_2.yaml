# 001 Fig. 3.2: the five Stable-Baselines3 algorithms with their default settings on the
# balance-and-position task, reward (3.6) r_x = exp(-|x - xd|), 1e5 env steps each; theta0
# in +-0.05 rad, |theta| > 45 deg or |x| > 0.65 m ends an episode (balance.yaml). Thesis:
# every algorithm passes 400 of 500; A2C and PPO train much faster (wall time) than the
# three off-policy ones; A2C, PPO and SAC were good in every trial, DDPG and TD3 "did not
# converge every time" (the number of trials is not stated: we run 5 seeds).
# Deviation from balance.yaml, per Table 3.2: xd drawn in [-0.65, 0.65] (not [-0.5, 0.5]).
# Networks: SB3 defaults per learner (A2C/PPO 64-64 tanh, SAC/DDPG 256-256 relu in rlx's
# defaults, TD3 400-300), as the figure says "default settings of Stable-Baselines3"; the
# 2 x 128 of section 3.2 is applied only where the thesis names it (fig_3_6_9.yaml).
# Run: rlx sweep scenarios/cartpole/fig_3_2.yaml --jobs 2 --out sweeps/fig_3_2
# (docs/reproductions.md, "001 chapter 3": cost, table and verdict per claim)
name: fig-3-2
description: 001 Fig. 3.2, A2C/DDPG/PPO/SAC/TD3 (SB3 defaults) on reward (3.6), 1e5 steps
base: balance.yaml
set:
  env.goals.xd: uniform(-0.65, 0.65)
  train.steps: 100000
  train.eval: {every: 10000, episodes: 10}
grid:
  learner.type: [a2c, ddpg, ppo, sac, td3]
seeds: 5
metrics:
  - eval.mean_return       # the final greedy evaluation (10 episodes), max 500
  - best_eval.mean_return  # the best of the ten evaluations during training
  - train.wall_s           # training time (timing.csv; rlx diff skips it)
  - train.steps_per_s
table:
  rows: learner.type
  baseline: {learner.type: ppo}
