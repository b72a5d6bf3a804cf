# Least-squares policy iteration (learner lspi; Lagoudakis & Parr 2003, seed 000 slide 20)
# balancing Doya's pendulum (m = 1, l = 1, g = 9.81, mu = 0.01) upright with three torques.
# As in L&P's inverted-pendulum experiment: episodes start near upright, the samples come
# from a uniformly random policy, and an episode fails when the pendulum passes horizontal.
# Issue 4 acceptance: a whole 3000-step (60 s) episode in 9 of 10 evaluation episodes.
name: pendulum-balance-lspi
description: Balance Doya's pendulum from |theta| < 0.2 rad with torques -5, 0, 5 N m (LSPI)
plant:
  type: pendulum
  dt: 0.02
env:
  max_steps: 3000
  init:
    theta: uniform(-0.2, 0.2)
    omega: 0
  observe: [wrap(theta), omega]
  actions: [-5, 0, 5]
  terminate_if: abs(wrap(theta)) > pi/2
  success_if: step >= 3000
reward:
  # L&P's reward: 0 while up, -1 on the failing step (cos(theta) works as well).
  term: expr
  formula: "abs(wrap(theta)) > pi/2 ? -1 : 0"
learner:
  type: lspi
  rbf_centres: [5, 5]
  rbf_low: [-pi/2, -4]
  rbf_high: [pi/2, 4]
  rbf_width: 1
  gamma: 0.95
  # The Gaussians at the grid's edge see few samples; without the ridge term their weights
  # are ill-determined and the greedy policy fails for about a third of the seeds
  # (docs/learners-rbf.md).
  ridge: 1
  samples_per_iteration: 10000
  epsilon: 1
train:
  steps: 20000
  seeds: [0, 1, 2]
  eval: {every: 10000, episodes: 10}
