# CI's regression check: a few seconds of tabular Q-learning on the Gymnasium cart-pole twin
# (double precision only, no networks, so the figures do not depend on the CPU's vector
# width), two learning rates x three seeds = 6 trials. The test suite runs this grid and
# diffs its table.csv against results/golden/golden_grid_table.csv; a change that moves
# results fails until that file is deliberately regenerated (docs/sweeps.md says how).
name: golden-grid
description: CI golden grid, tabular Q-learning on cartpole_gym, learning rate x 3 seeds
base: ../cartpole/gym_q_learning.yaml
set:
  train.steps: 8000
  train.eval: {every: 4000, episodes: 10}
grid:
  learner.learning_rate: [0.5, 0.1]
seeds: 3
metrics:
  - eval.mean_return
  - best_eval.mean_return
  - train.episodes
  - name: return_from_tilt   # the greedy policy from one fixed initial state
    evaluate:
      episodes: 1
      set: {env.init.x: 0, env.init.x_dot: 0, env.init.theta: 0.1, env.init.theta_dot: 0}
    value: mean_return
table:
  rows: learner.learning_rate
  baseline: {learner.learning_rate: 0.5}
