# Gymnasium Pendulum-v1, step for step: the same dynamics, clipping, reward and 200-step
# episodes, so rlx results can be compared with other libraries on the identical task.
name: pendulum-gym-ppo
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
# PPO with RL Zoo's Pendulum-v1 settings (4 envs, n_steps 1024, gamma 0.9) and 64-64 networks.
learner:
  type: ppo
  hidden: [64, 64]
  n_steps: 1024
  gae_lambda: 0.95
  gamma: 0.9
  n_epochs: 10
  ent_coef: 0.0
  learning_rate: 1.0e-3
  clip_range: 0.2
train:
  steps: 200000
  n_envs: 4
  seeds: [0, 1, 2]
  eval: {every: 20000, episodes: 10}
