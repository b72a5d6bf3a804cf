# 001 section 3.3.1, "training performance for the first reward term": balance the
# pendulum upright and drive the cart to a random target xd, rewarded by
# r_x = exp(-|x - xd|) (eq. 3.6). A cumulative reward of about 400 of 500 is "good".
name: cartpole-balance
description: Cart-pole balance and positioning, 001 eq. (3.6); theta0 = 0 +- 0.05 rad
plant:
  type: cartpole
  integrator: {method: dp45, rtol: 1.0e-6, atol: 1.0e-9}
  dt: 0.02
env:
  max_steps: 500
  init:
    x: 0
    v: 0
    theta: uniform(-0.05, 0.05)
    omega: 0
  goals:
    xd: uniform(-0.5, 0.5)
  observe: [x, v, cos(theta), sin(theta), omega, xd]
  terminate_if: [abs(x) > 0.65, abs(theta) > pi/4]
  success_if: abs(x - xd) < 0.05 && abs(theta) < 0.1
  error: abs(x - xd)
reward:
  term: exponential
  error: x - xd
  scale: 1
  argument: linear
control:
  # For `rlx simulate --policy lqr`: regulate to x = 0, upright.
  lqr: {q: [10, 1, 10, 1], r: [0.1]}
