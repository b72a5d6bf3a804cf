# 002 Table 4.1: cumulative reward of the trained DQN (the thesis's form: Q(s, a) network,
# golden-section greedy action; learner dqn_continuous) on the MEUR longitudinal model for
# five network structures, everything else as Table 4.6 (scenarios/meur/longitudinal_dqn.yaml).
# The thesis trains 100 training steps and then reports the cumulative reward of one run
# from the fixed initial state (theta_p, dtheta_p, phi_dw, dphi_dw) = (0.2, 0, 5, 0).
# Thesis figures: 957, 3478, 3416, 3213, 3146 (one training each).
# Ours, not the thesis's (it states none of them): 20 s episodes (200 steps of 0.1 s), the
# termination at |theta_p| > 0.6 rad, the reward's weights and ranges (rlx list rewards
# meur_longitudinal), the 10 seeds and the 20,000-step budget below.
# Run: rlx sweep scenarios/meur/table_4_1.yaml   (results: docs/reproductions.md)
name: table-4-1
description: 002 Table 4.1, NN structures of the longitudinal DQN, cumulative reward from (0.2, 0, 5, 0)
base: longitudinal_dqn.yaml
# Budget: the base's 20,000 env steps (100 full 20 s episodes). The thesis's 100 "training
# steps" are episodes, but with `--set train.episodes=100` our agents fall within a few
# steps in most episodes and 100 episodes are 377 to 1,056 steps: none learns to balance
# (docs/reproductions.md). A falling agent therefore gets more, shorter episodes (and fits).
grid:
  learner.hidden: [[50, 50], [100, 100], [200, 200], [100, 100, 100], [200, 200, 200]]
seeds: 10
metrics:
  - name: cumulative_reward
    evaluate:
      episodes: 1
      set: {env.init.theta_p: 0.2, env.init.dtheta_p: 0, env.init.phi_dw: 5, env.init.dphi_dw: 0}
    value: mean_return
  - name: final_pitch_error  # |phi_dw - phi_dp| at the end of that run (the scenario's env.error)
    evaluate:
      episodes: 1
      set: {env.init.theta_p: 0.2, env.init.dtheta_p: 0, env.init.phi_dw: 5, env.init.dphi_dw: 0}
    value: mean_final_error
  - eval.mean_return
  - train.wall_s
table:
  rows: learner.hidden
  baseline: {learner.hidden: [100, 100]}
