# 001 section 3.3.1, "training performance for the second reward term": swing the pendulum up
# from a random state, rewarded by the swing-up-only r_theta = 1 - |theta|/s_theta (eq. 3.7,
# s_theta = pi, Table 3.3; theta folded into (-pi, pi]), at most 500 per episode. The thesis
# trains "until the reward passes 350" for Fig. 3.4. Observations as Table 3.2 with od = +1
# (swing up) throughout and xd drawn in Table 3.2's range [-0.65, 0.65] (r_theta ignores it).
name: cartpole-swingup-only
description: Cart-pole swing-up only, 001 eq. (3.7), od = +1, random initial state
plant:
  type: cartpole
  integrator: {method: dp45, rtol: 1.0e-6, atol: 1.0e-9}
  dt: 0.02
env:
  max_steps: 500
  # "randomly initialize the states of the pendulum in valid ranges" (distribution unstated):
  # our assumption, as swingup.yaml.
  init:
    x: uniform(-0.5, 0.5)
    v: 0
    theta: uniform(-pi, pi)
    omega: 0
  goals:
    xd: uniform(-0.65, 0.65)
    od: 1
  observe: [x, v, cos(theta), sin(theta), omega, xd, od]
  terminate_if: abs(x) > 0.65
  error: abs(wrap(theta))
reward:
  term: linear_decay
  error: wrap(theta)
  scale: pi
control:
  lqr: {q: [10, 1, 10, 1], r: [0.1]}
