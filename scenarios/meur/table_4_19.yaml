# 002 Table 4.19, Adam's learning rate of the lateral A2C.
# Thesis: 0.01 2453 (too slow), 0.05 3191 (best), 0.1 3188, 0.2 3160, 0.3 2940.
# Block 4.17-4.20 (lateral A2C, learner a2c_meur): one factor varied around section 4.3's
# settings (scenarios/meur/lateral_a2c.yaml: 2 x 100, selu, mean bounded to the torque limit, Adam 0.05,
# 1000 experiences per training step, batch 100, 100 epochs, Glorot uniform, gamma 0.9),
# cumulative reward of one greedy run from eq. (4.1), (theta_r, dtheta_r, phi_rw, dphi_rw) = (-0.2, 0, 0, 0), after
# 1000 training steps (= episodes: one fit per finished episode), as the thesis reports it.
# Ours, not the thesis's (it states none of them): the 20 s episodes, the termination at
# |theta_r| > 0.6 rad, the training start distribution, the reward's weights and ranges plus the +1 per step alive bonus,
# the policy's std bounds, the seeds and the 200,000-step cap.
# The thesis trains once per setting; its own repeat spread for this block's baseline is
# 372 (2819, 3014, 3191, 2922 in Tables 4.17-4.20).
# Status: a2c_meur has not yet been shown to learn these tasks (docs/reproductions.md, 002
# A2C); the grid is shipped so that the run is one command once it does.
# Run: rlx sweep scenarios/meur/table_4_19.yaml --jobs 2   (results: docs/reproductions.md)
name: table-4-19
description: 002 Table 4.19, Adam's learning rate of the lateral A2C
base: lateral_a2c.yaml
set:
  train.episodes: 1000
  train.steps: 200000
grid:
  learner.learning_rate: [0.01, 0.05, 0.1, 0.2, 0.3]
seeds: 5
metrics:
  - name: cumulative_reward  # the thesis's number: one greedy run from the test start (4.1)
    evaluate:
      episodes: 1
      set: {env.init.theta_r: -0.2, env.init.dtheta_r: 0, env.init.phi_rw: 0, env.init.dphi_rw: 0}
    value: mean_return
  - name: balanced_steps  # steps of that run before |theta_r| > 0.6 (200 = the whole 20 s)
    evaluate:
      episodes: 1
      set: {env.init.theta_r: -0.2, env.init.dtheta_r: 0, env.init.phi_rw: 0, env.init.dphi_rw: 0}
    value: mean_length
  - eval.mean_return
  - train.steps
  - train.wall_s
table:
  rows: learner.learning_rate
  baseline: {learner.learning_rate: 0.05}
