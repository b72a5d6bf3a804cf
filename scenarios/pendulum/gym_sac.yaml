# Gymnasium Pendulum-v1, step for step: the same dynamics, clipping, reward and 200-step
# episodes, so rlx results can be compared with other libraries on the identical task.
name: pendulum-gym-sac
description: Twin of Gymnasium Pendulum-v1 (g = 10, dt = 0.05, |u| <= 2, |omega| <= 8)
plant:
  type: pendulum_gym
env:
  max_steps: 200
  init:
    theta: uniform(-pi, pi)
    omega: uniform(-1, 1)
  observe: [cos(theta), sin(theta), omega]
reward:
  term: gym_pendulum
control:
  lqr: {q: [1, 0.1], r: [0.001]}
  pd: [{error: wrap(theta), rate: omega, kp: 10, kd: 2}]
# SAC with RL Zoo's Pendulum-v1 settings (learning_rate 1e-3) and 64-64 networks.
learner:
  type: sac
  hidden: [64, 64]
  learning_rate: 1.0e-3
train:
  steps: 20000
  seeds: [0, 1, 2]
  eval: {every: 2000, episodes: 10}
# Control metrics of rlx eval and rlx simulate (docs/evaluation.md): the angle from upright.
# It is a distance, so settling and rise time measure the swing-up and overshoot is 0.
metrics:
  error: abs(wrap(theta))
  band_kind: absolute
  band: 0.1  # rad
