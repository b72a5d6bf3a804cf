# 002 section 4.3: the thesis's A2C (Algorithm 3, learner a2c_meur) on the MEUR roll axis.
# Plant, integrator, episode and reward as scenarios/meur/lateral.yaml, with the output
# capped at the 8 N m of the reaction-wheel motor. Test start: eq. (4.1) with roll for
# pitch, (theta_r, dtheta_r, phi_rw, dphi_rw) = (-0.2, 0, 0, 0):
#   rlx eval DIR/seed0/checkpoint.safetensors --set env.init.theta_r=-0.2
# What is the thesis's and what is ours: as scenarios/meur/longitudinal_a2c.yaml (2 x 100,
# selu, Adam 0.05, 1000 experiences, batch 100, 100 epochs, Glorot uniform, gamma 0.9 are the
# thesis's; episode length, termination, start distribution and std bounds are ours).
name: meur-lateral-a2c
description: MEUR roll balance, 002 A2C (Algorithm 3, Gaussian policy, target value net)
plant:
  type: meur_lateral
  params: {linear: false}
  integrator: {method: rk4, substeps: 1}
  dt: 0.1
env:
  max_steps: 200
  init:
    theta_r: uniform(-0.2, 0.2)
  observe: [theta_r, dtheta_r, dphi_rw]
  terminate_if: abs(theta_r) > 0.6
  success_if: abs(theta_r) < 0.05
# Reward (3.21) is a sum of penalties (<= 0 per step), so ending an episode early would pay;
# the +1 per step alive bonus (ours, as in lateral_dqn.yaml) makes staying up worth more.
reward:
  sum:
    - {term: meur_lateral}
    - {term: expr, formula: "1"}
learner:
  type: a2c_meur
  hidden: [100, 100]
  activation: selu
  init: glorot_uniform
  learning_rate: 0.05
  gamma: 0.9
  train_samples: 1000
  batch_size: 100
  n_epochs: 100
train:
  steps: 40000  # at most 200 training steps (episodes of 200 steps); see docs/reproductions.md
  seeds: [0]
  eval: {every: 4000, episodes: 5}
