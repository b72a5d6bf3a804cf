# Doya's torque-limited pendulum swing-up (seed 000; Doya 2000): start hanging down,
# reward cos(theta) (1 upright, -1 down), 20 s episodes. The torque limit of 5 N m is below
# m g l = 9.81 N m, so the pendulum must be swung up in several swings.
name: pendulum-swingup
description: Doya's torque-limited pendulum swing-up, r = cos(theta), 20 s episodes
plant:
  type: pendulum
  dt: 0.02
env:
  max_steps: 1000
  init:
    theta: uniform(-pi, pi)
    omega: 0
  observe: [cos(theta), sin(theta), omega]
  success_if: abs(wrap(theta)) < 0.3
reward:
  term: expr
  formula: cos(theta)
control:
  lqr: {q: [10, 1], r: [0.1]}
  pd: [{error: wrap(theta), rate: omega, kp: 30, kd: 5}]
