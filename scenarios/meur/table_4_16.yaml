# 002 Table 4.16, discount factor of the longitudinal A2C.
# Thesis: 0.5 1407, 0.6 2439, 0.7 2685, 0.8 2832, 0.9 2916 (best; monotone in gamma).
# Block 4.13-4.16 (longitudinal A2C, learner a2c_meur): one factor varied around section 4.3's
# settings (scenarios/meur/longitudinal_a2c.yaml: 2 x 100, selu, mean bounded to the torque limit, Adam 0.05,
# 1000 experiences per training step, batch 100, 100 epochs, Glorot uniform, gamma 0.9),
# cumulative reward of one greedy run from eq. (4.1), (theta_p, dtheta_p, phi_dw, dphi_dw) = (-0.2, 0, 0, 0), after
# 1000 training steps (= episodes: one fit per finished episode), as the thesis reports it.
# Ours, not the thesis's (it states none of them): the 20 s episodes, the termination at
# |theta_p| > 0.6 rad, the training start distribution, the reward's weights and ranges,
# the policy's std bounds, the seeds and the 200,000-step cap.
# The thesis trains once per setting; its own repeat spread for this block's baseline is
# 285 (3018, 2971, 3201, 2916 in Tables 4.13-4.16).
# Status: a2c_meur has not yet been shown to learn these tasks (docs/reproductions.md, 002
# A2C); the grid is shipped so that the run is one command once it does.
# Run: rlx sweep scenarios/meur/table_4_16.yaml --jobs 2   (results: docs/reproductions.md)
name: table-4-16
description: 002 Table 4.16, discount factor of the longitudinal A2C
base: longitudinal_a2c.yaml
set:
  train.episodes: 1000
  train.steps: 200000
grid:
  learner.gamma: [0.5, 0.6, 0.7, 0.8, 0.9]
seeds: 5
metrics:
  - name: cumulative_reward  # the thesis's number: one greedy run from the test start (4.1)
    evaluate:
      episodes: 1
      set: {env.init.theta_p: -0.2, env.init.dtheta_p: 0, env.init.phi_dw: 0, env.init.dphi_dw: 0}
    value: mean_return
  - name: balanced_steps  # steps of that run before |theta_p| > 0.6 (200 = the whole 20 s)
    evaluate:
      episodes: 1
      set: {env.init.theta_p: -0.2, env.init.dtheta_p: 0, env.init.phi_dw: 0, env.init.dphi_dw: 0}
    value: mean_length
  - name: final_distance  # |phi_dw - phi_dp| [rad] at the end of that run (env.error)
    evaluate:
      episodes: 1
      set: {env.init.theta_p: -0.2, env.init.dtheta_p: 0, env.init.phi_dw: 0, env.init.dphi_dw: 0}
    value: mean_final_error
  - eval.mean_return
  - train.steps
  - train.wall_s
table:
  rows: learner.gamma
  baseline: {learner.gamma: 0.9}
