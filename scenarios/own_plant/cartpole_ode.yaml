# The 001 cart-pole (eq. 3.1, Table 3.1) written as a plant of the scenario: the same model as
# the built-in `cartpole` (plants/cartpole.cpp), here as formulas. The task is
# scenarios/cartpole/balance.yaml's: balance upright and drive the cart to a random target xd.
# tests/test_ode_plant.cpp checks that it matches the built-in plant to 1e-9 over 500 steps
# under dp45 and cvode, and that its LQR gains match to 1e-6.
name: cartpole-ode-balance
description: The 001 cart-pole as an ode plant; balance and positioning, 001 eq. (3.6)
plant:
  type: ode
  summary: inverted pendulum on a cart, cart acceleration as input (001 eq. 3.1)
  states:
    - {name: x, unit: m, doc: cart position}
    - {name: v, unit: m/s, doc: cart velocity}
    - {name: theta, unit: rad, doc: pendulum angle from upright (not wrapped)}
    - {name: omega, unit: rad/s, doc: pendulum angular velocity}
  inputs:
    - {name: u, unit: m/s^2, range: [-u_max, u_max], doc: cart acceleration}
  params:
    m: {value: 0.3553, unit: kg, range: [1e-6, 1e3], doc: pendulum mass}
    a: {value: 0.42, unit: m, range: [1e-6, 1e2], doc: hinge to pendulum centre of mass}
    J: {value: 0.03614, unit: kg m^2, range: [0, 1e3], doc: pendulum inertia about its centre of mass}
    d: {value: 0.005, unit: N m s, range: [0, 1e3], doc: hinge friction coefficient}
    g: {value: 9.81, unit: m/s^2, range: [0, 1e2], doc: gravitational acceleration}
    u_max: {value: 10, unit: m/s^2, range: [1e-6, 1e4], doc: cart acceleration limit (input bound)}
  derivatives:
    x: v
    v: u
    theta: omega
    # eq. (3.1): (g m a sin(theta) - d omega + m a cos(theta) u) / (a^2 m + J); u arrives
    # clipped to its range.
    omega: (g*m*a*sin(theta) - d*omega + m*a*cos(theta)*u) / (a*a*m + J)
  outputs:
    energy:
      formula: 0.5*(J + m*a*a)*omega*omega + m*g*a*cos(theta)
      unit: J
      doc: pendulum energy (conserved for d = 0, u = 0)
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
