# DQN on the Gymnasium CartPole-v1 twin with RL Zoo's CartPole-v1 DQN hyperparameters
# (rl-baselines3-zoo hyperparams/dqn.yml), its 50,000-step budget included (the linear
# epsilon ramp spans exploration_fraction of the budget: 8,000 steps). Issue 4 acceptance: a
# mean greedy return >= 475 (10 episodes) within 100,000 steps for seeds 0, 1, 2. Measured
# with `rlx train`: >= 475 first at 22,500 / 22,500 / 30,000 steps; DQN on CartPole
# oscillates after that (final evaluations 117 / 500 / 231), so read the best, not the last.
name: cartpole-gym-dqn
description: Twin of Gymnasium CartPole-v1 (force +-10 N, |x| <= 2.4, |theta| <= 12 deg, 500 steps)
plant:
  type: cartpole_gym
  integrator: {method: euler, substeps: 1}
  dt: 0.02
env:
  max_steps: 500
  init:
    x: uniform(-0.05, 0.05)
    x_dot: uniform(-0.05, 0.05)
    theta: uniform(-0.05, 0.05)
    theta_dot: uniform(-0.05, 0.05)
  observe: [x, x_dot, theta, theta_dot]
  actions: [-10, 10]
  # Gymnasium: terminated = x < -2.4 or x > 2.4 or theta < -12 deg or theta > 12 deg.
  terminate_if: [abs(x) > 2.4, abs(theta) > 12*2*pi/360]
reward:
  # 1 per step, the terminating step included (Gymnasium's CartPole-v1 reward).
  term: expr
  formula: "1"
learner:
  type: dqn
  learning_rate: 2.3e-3
  batch_size: 64
  buffer_size: 100000
  learning_starts: 1000
  gamma: 0.99
  target_update_interval: 10
  train_freq: 256
  gradient_steps: 128
  exploration_fraction: 0.16
  exploration_final_eps: 0.04
  hidden: [256, 256]
train:
  steps: 50000
  seeds: [0, 1, 2]
  eval: {every: 2500, episodes: 10}
