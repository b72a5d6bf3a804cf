# Tabular Q-learning on the Gymnasium CartPole-v1 twin over Barto et al.'s classic boxes:
# the cart's position and velocity are ignored (1 bin each), the pole's angle gets 6 cells
# and its rate 12. Issue 4 acceptance: mean greedy return >= 195 (here over 100 episodes);
# measured: reached within 10,000-30,000 steps and 500 held to 100,000 steps, seeds 0-9.
name: cartpole-gym-q-learning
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
  type: q_learning
  bins: [1, 1, 6, 12]
  low: [-2.4, -3, -0.21, -3]
  high: [2.4, 3, 0.21, 3]
  learning_rate: 0.5
  learning_rate_final: 0.05
  learning_rate_decay: 0.99
  gamma: 0.999
  exploration_schedule: exponential_per_episode
  exploration_initial_eps: 1
  exploration_decay: 0.97
  exploration_final_eps: 0
train:
  steps: 50000
  seeds: [0, 1, 2]
  eval: {every: 5000, episodes: 100}
