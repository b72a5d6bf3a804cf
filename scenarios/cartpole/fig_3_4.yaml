# 001 Fig. 3.4: PPO and SAC (SB3 defaults) on the swing-up-only reward (3.7), trained "until
# the reward passes 350", then aborted. Thesis: PPO needs about 880e3 env steps, SAC about
# 80e3 (11x fewer); the ratio of training time to reward is similar for both.
# Our rule (train.stop_when): stop at the first greedy evaluation (10 episodes, every 5,000
# steps, so steps_to_threshold has a resolution of 5,000) whose mean return is >= 350, as
# SB3's StopTrainingOnRewardThreshold does. The thesis does not say whether its 350 was the
# training-episode mean or an evaluation; ours is the greedy evaluation. Budget cap 2e6
# steps; a trial that never reaches 350 has threshold_reached 0 and empty steps/time cells
# (its steps are not averaged in: read threshold_reached.mean beside them).
# Run: rlx sweep scenarios/cartpole/fig_3_4.yaml --jobs 2 --out sweeps/fig_3_4
name: fig-3-4
description: 001 Fig. 3.4, PPO vs SAC on reward (3.7), steps and time to a return of 350
base: swingup_only.yaml
set:
  train.steps: 2000000
  train.eval: {every: 5000, episodes: 10}
  train.stop_when: {metric: mean_return, at_least: 350}
grid:
  learner.type: [ppo, sac]
seeds: 3
metrics:
  - train.threshold_reached  # 1 when the rule stopped the trial, 0 when the cap did
  - train.steps_to_threshold
  - train.time_to_threshold  # wall seconds (timing.csv; rlx diff skips it)
  - eval.mean_return
table:
  rows: learner.type
  baseline: {learner.type: ppo}
