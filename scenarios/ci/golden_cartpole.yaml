# CI's second regression check, derived from scenarios/cartpole/fig_3_4.yaml (001 Fig. 3.4,
# PPO vs SAC on the swing-up-only reward (3.7) until a return threshold): the cheap on-policy
# pair PPO and A2C, 3 seeds, at most 12,000 steps, the rule at a greedy return of 150 (PPO
# reaches it after its first updates, at 6,000-7,000 steps; A2C not), the best-of-3 table
# (table.best) and mean_sq_final_error of a 20-episode evaluation.
# It exercises the cart-pole (DP45), the chapter-3 reward, train.stop_when with its
# steps_to_threshold, best-of-k and mean_sq_final_error, so a change that shifts these
# results fails CI. The test suite diffs its table.csv against
# results/golden/golden_cartpole_table.csv (docs/sweeps.md says how to regenerate it).
# Unlike golden_grid.yaml it trains float networks: a build for another vector width
# (-march=native on a CPU without AVX-512) may differ; see docs/sweeps.md.
name: golden-cartpole
description: CI golden grid from 001 Fig. 3.4, PPO and A2C on reward (3.7) with a stop rule, 3 seeds
base: ../cartpole/swingup_only.yaml
set:
  train.steps: 12000
  train.eval: {every: 1000, episodes: 3}
  train.stop_when: {metric: mean_return, at_least: 150}
grid:
  learner.type: [ppo, a2c]
seeds: 3
metrics:
  - train.threshold_reached
  - train.steps_to_threshold
  - train.steps
  - eval.mean_return
  - best_eval.mean_return
  - name: final_sq_angle   # mean of |wrap(theta)|^2 at the episode end, 20 episodes
    evaluate: {episodes: 20, seed: 1}
    value: mean_sq_final_error
table:
  rows: learner.type
  best: {by: best_eval.mean_return, pick: max}
