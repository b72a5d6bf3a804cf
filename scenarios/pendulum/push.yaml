# Disturbance rejection (001 Fig. 3.9's push, on Doya's pendulum): LQR holds the pendulum
# upright, a push at t = 2 s adds 1.5 rad/s to omega, and from 5 s to 7 s a constant
# 1 N m torque (a gust, added to the motor's clipped torque) leans on it. The angle sensor
# drops 10 % of its samples (the last one is held); `rlx simulate --policy lqr` uses the
# true state, so the faults show in the obs: columns and in policies trained on them.
name: pendulum-push
description: Doya's pendulum balanced upright, pushed at 2 s, 1 N m gust from 5 to 7 s
plant:
  type: pendulum
  dt: 0.02
env:
  max_steps: 500
  init:
    theta: uniform(-0.05, 0.05)
    omega: 0
  observe: [cos(theta), sin(theta), omega]
  terminate_if: abs(wrap(theta)) > pi/2
  success_if: abs(wrap(theta)) < 0.05
  sensors:
    - {type: drop, variable: theta, probability: 0.1}
  disturbances:
    - {type: impulse, variable: omega, at: 2.0, value: 1.5}
    - {type: input, input: u, steps: [[0, 0], [5.0, 1.0], [7.0, 0]]}
reward:
  term: expr
  formula: cos(theta)
control:
  lqr: {q: [10, 1], r: [0.1]}
  pd: [{error: wrap(theta), rate: omega, kp: 30, kd: 5}]
