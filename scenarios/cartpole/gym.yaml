# Gymnasium CartPole-v1, step for step: the same dynamics (Euler, tau = 0.02), reset,
# termination, reward and 500-step limit, so rlx results compare with other libraries on the
# identical task. Two actions: push left (index 0, -10 N) or right (index 1, +10 N).
name: cartpole-gym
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
