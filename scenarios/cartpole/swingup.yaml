# 001 sections 3.2.2 and 3.3.2: swing up (od = +1) or down (od = -1) and position the cart
# at xd, rewarded by r = r_x * r_theta (eqs. 3.2 to 3.5, Table 3.3: s_x = 1.3 m, s_theta = pi).
name: cartpole-swingup
description: Cart-pole swing-up/down and positioning with the combined reward, 001 eq. (3.5)
plant:
  type: cartpole
  integrator: {method: dp45, rtol: 1.0e-6, atol: 1.0e-9}
  dt: 0.02
env:
  max_steps: 500
  init:
    x: uniform(-0.5, 0.5)
    v: 0
    theta: uniform(-pi, pi)
    omega: 0
  goals:
    xd: uniform(-0.5, 0.5)
    od: choice(-1, 1)
  observe: [x, v, cos(theta), sin(theta), omega, xd, od]
  terminate_if: abs(x) > 0.65
reward:
  term: cartpole_combined
control:
  lqr: {q: [10, 1, 10, 1], r: [0.1]}
