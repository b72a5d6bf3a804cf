# REINFORCE (Williams 1992; seed 001 eqs. 2.43-2.44) on the Gymnasium Pendulum-v1 twin: a
# Monte-Carlo policy gradient with a value baseline. Far less sample-efficient than SAC or
# PPO on this task, and high-variance: from about -1200 (untrained), 1M steps gave final
# greedy returns of -101, -329 and -975 for `rlx train` seeds 0, 1, 2 (and about -150 for
# seeds 0, 1, 2 of tests/test_reinforce.cpp's loop, which draws other random streams).
name: pendulum-gym-reinforce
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
learner:
  type: reinforce
  baseline: value
  gamma: 0.95
  learning_rate: 3.0e-3
  normalize_advantage: true
  episodes_per_update: 4
  hidden: [64, 64]
train:
  steps: 1000000
  n_envs: 4
  seeds: [0, 1, 2]
  eval: {every: 100000, episodes: 10}
