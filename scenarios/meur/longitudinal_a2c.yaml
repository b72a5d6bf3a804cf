# 002 section 4.3: the thesis's A2C (Algorithm 3, learner a2c_meur) on the MEUR pitch axis.
# Plant, integrator, episode and reward as scenarios/meur/longitudinal.yaml (copied: a
# scenario has no base). The thesis's
# A2C test start is eq. (4.1): (theta_p, dtheta_p, phi_dw, dphi_dw) = (-0.2, 0, 0, 0):
#   rlx eval DIR/seed0/checkpoint.safetensors --set env.init.theta_p=-0.2 --set env.init.phi_dw=0
# What is the thesis's and what is ours:
#   thesis (section 4.3): 2 x 100 hidden, selu, linear outputs with the policy mean bound to
#     the 1.25 N m torque limit, Adam 0.05, 1000 experiences per training step, batch 100,
#     100 epochs, Glorot uniform, gamma 0.9, one training step per episode;
#   ours: 20 s episodes ending at |theta_p| > 0.6 rad (the thesis gives neither), the
#     training start distribution (it says "random initial conditions"), the policy's
#     standard-deviation bounds (min_std, max_std) and the replay capacity.
name: meur-longitudinal-a2c
description: MEUR pitch balance and positioning, 002 A2C (Algorithm 3, Gaussian policy, target value net)
plant:
  type: meur_longitudinal
  params: {linear: false}
  integrator: {method: rk4, substeps: 1}
  dt: 0.1
env:
  max_steps: 200
  init:
    theta_p: uniform(-0.2, 0.2)
    phi_dw: uniform(-1, 1)  # ours: starts near the set point
  goals:
    phi_dp: 0
  observe: [theta_p, dtheta_p, phi_dw, dphi_dw]
  terminate_if: abs(theta_p) > 0.6
  success_if: abs(theta_p) < 0.05
  error: abs(phi_dw - phi_dp)  # distance to the set point at the episode end (rlx eval)
reward:
  term: meur_longitudinal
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
