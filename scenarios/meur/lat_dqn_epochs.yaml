# 002 section 4.2 / Fig. 4.8 (text only), epochs per fit of the lateral DQN.
# Thesis (Fig. 4.8, MAE curves, no numbers): consistent. update.val_loss is the last fit's
# held-out MAE; the curves (training and held-out MAE after every epoch of every 10th fit)
# are in each trial's fit_curves.csv (learner.fit_curves_every; recording changes no result).
# Block 4.7-4.11 (lateral DQN): one factor varied around Table 4.12
# (scenarios/meur/lateral_dqn.yaml), cumulative reward of one greedy run from
# (theta_r, dtheta_r, phi_rw, dphi_rw) = (0.2, 0, 0, 0) after training, as the thesis reports it.
# Ours, not the thesis's (it states none of them): the 20 s episodes, the termination at
# |theta_r| > 0.6 rad, the training start distribution, the reward's weights and ranges plus
# the +1 per step alive bonus (lateral_dqn.yaml), the seeds and the 20,000-step budget.
# The thesis trains once per setting; its own repeat spread for this block's baseline is 569
# (2943, 2930, 2993, 3499, 3012 in Tables 4.7-4.11).
# Run: rlx sweep scenarios/meur/lat_dqn_epochs.yaml --jobs 2   (results: docs/reproductions.md)
name: lat-dqn-epochs
description: 002 section 4.2 / Fig. 4.8 (text only), epochs per fit of the lateral DQN
base: lateral_dqn.yaml
set:
  learner.fit_curves_every: 10  # fit_curves.csv: Keras' history of fits 10, 20, ...
grid:
  learner.epochs: [50, 100, 200, 300]
seeds: 5
metrics:
  - name: cumulative_reward  # the thesis's number: one greedy run from the test start
    evaluate:
      episodes: 1
      set: {env.init.theta_r: 0.2, env.init.dtheta_r: 0, env.init.phi_rw: 0, env.init.dphi_rw: 0}
    value: mean_return
  - name: balanced_steps  # steps of that run before |theta_r| > 0.6 (200 = the whole 20 s)
    evaluate:
      episodes: 1
      set: {env.init.theta_r: 0.2, env.init.dtheta_r: 0, env.init.phi_rw: 0, env.init.dphi_rw: 0}
    value: mean_length
  - eval.mean_return
  - update.val_loss  # MAE of the last fit on its held-out 30 %
  - train.episodes   # = fits (one per finished episode)
  - train.wall_s
table:
  rows: learner.epochs
  baseline: {learner.epochs: 200}
