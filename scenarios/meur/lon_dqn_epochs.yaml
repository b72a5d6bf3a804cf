# 002 section 4.1 / Fig. 4.2 (text only), epochs per fit of the longitudinal DQN.
# Thesis (Fig. 4.2, MAE curves, no numbers): consistent, no overfitting, the MAE barely falls
# beyond 200 epochs. update.val_loss is the MAE of the last fit on its held-out 30 %;
# the figure's curves, the training and held-out MAE after every epoch of every 10th fit,
# are in each trial's fit_curves.csv (learner.fit_curves_every; recording changes no result).
# Block 4.1-4.5 (longitudinal DQN): one factor varied around Table 4.6
# (scenarios/meur/longitudinal_dqn.yaml), cumulative reward of one greedy run from
# (theta_p, dtheta_p, phi_dw, dphi_dw) = (0.2, 0, 5, 0) after training, as the thesis reports it.
# Ours, not the thesis's (it states none of them): the 20 s episodes, the termination at
# |theta_p| > 0.6 rad, the training start distribution, the reward's weights and ranges
# (rlx list rewards meur_longitudinal), the seeds and the 20,000-step budget (100 episodes of
# 200 steps when none falls; docs/reproductions.md, Table 4.1, says why not 100 episodes).
# The thesis trains once per setting; its own repeat spread for this block's baseline is 39
# (3478, 3479, 3470, 3488, 3449 in Tables 4.1-4.5).
# Run: rlx sweep scenarios/meur/lon_dqn_epochs.yaml --jobs 2   (results: docs/reproductions.md)
name: lon-dqn-epochs
description: 002 section 4.1 / Fig. 4.2 (text only), epochs per fit of the longitudinal DQN
base: longitudinal_dqn.yaml
set:
  learner.fit_curves_every: 10  # fit_curves.csv: Keras' history of fits 10, 20, ...
grid:
  learner.epochs: [50, 100, 200, 300]
seeds: 5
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
  rows: learner.epochs
  baseline: {learner.epochs: 100}
