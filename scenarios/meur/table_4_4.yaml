# 002 Table 4.4, 'learning rate' (eq. 3.1's alpha) of the longitudinal DQN.
# Thesis: 0.1 3480, 0.3 3488 (best), 0.5 3325, 0.7 2553, 0.9 2974 (high rates oscillate).
# Its 'learning rate' is read as eq. (3.1)'s alpha in the target (Adam stays at 1e-3): values
# up to 0.9 are not workable Adam steps (docs/learners-dqn-continuous-reinforce.md); ours.
# Block 4.1-4.5 (longitudinal DQN): one factor varied around Table 4.6
# (scenarios/meur/longitudinal_dqn.yaml), cumulative reward of one greedy run from
# (theta_p, dtheta_p, phi_dw, dphi_dw) = (0.2, 0, 5, 0) after training, as the thesis reports it.
# Ours, not the thesis's (it states none of them): the 20 s episodes, the termination at
# |theta_p| > 0.6 rad, the training start distribution, the reward's weights and ranges
# (rlx list rewards meur_longitudinal), the seeds and the 20,000-step budget (100 episodes of
# 200 steps when none falls; docs/reproductions.md, Table 4.1, says why not 100 episodes).
# The thesis trains once per setting; its own repeat spread for this block's baseline is 39
# (3478, 3479, 3470, 3488, 3449 in Tables 4.1-4.5).
# Run: rlx sweep scenarios/meur/table_4_4.yaml --jobs 2   (results: docs/reproductions.md)
name: table-4-4
description: 002 Table 4.4, 'learning rate' (eq. 3.1's alpha) of the longitudinal DQN
base: longitudinal_dqn.yaml
grid:
  learner.alpha: [0.1, 0.3, 0.5, 0.7, 0.9]
seeds: 10
metrics:
  - name: cumulative_reward  # the thesis's number: one greedy run from the test start
    evaluate:
      episodes: 1
      set: {env.init.theta_p: 0.2, env.init.dtheta_p: 0, env.init.phi_dw: 5, env.init.dphi_dw: 0}
    value: mean_return
  - name: final_distance  # |phi_dw - phi_dp| [rad] at the end of that run (env.error)
    evaluate:
      episodes: 1
      set: {env.init.theta_p: 0.2, env.init.dtheta_p: 0, env.init.phi_dw: 5, env.init.dphi_dw: 0}
    value: mean_final_error
  - name: balanced_steps  # steps of that run before |theta_p| > 0.6 (200 = the whole 20 s)
    evaluate:
      episodes: 1
      set: {env.init.theta_p: 0.2, env.init.dtheta_p: 0, env.init.phi_dw: 5, env.init.dphi_dw: 0}
    value: mean_length
  - eval.mean_return
  - update.val_loss  # MAE of the last fit on its held-out 30 %
  - train.episodes   # = fits (one per finished episode)
  - train.wall_s
table:
  rows: learner.alpha
  baseline: {learner.alpha: 0.3}
