# The MEUR unicycle's roll axis (002 eqs. 2.9-2.10, Table 2.1), the built-in `meur_lateral`
# (plants/meur/meur_lateral.cpp, nonlinear), written as a plant of the scenario; the task is
# scenarios/meur/lateral.yaml's. tests/test_ode_plant.cpp checks that it matches the
# built-in plant over 500 steps and that its LQR gains match.
name: meur-lateral-ode
description: MEUR roll balance with the reaction wheel as an ode plant, 002 eqs. (2.9)-(2.10)
plant:
  type: ode
  summary: MEUR unicycle roll axis, reaction-wheel pendulum (002 sec. 2.1.1)
  states:
    - {name: theta_r, unit: rad, doc: roll angle from upright}
    - {name: dtheta_r, unit: rad/s, doc: roll rate}
    - {name: phi_rw, unit: rad, doc: reaction-wheel angle relative to the body}
    - {name: dphi_rw, unit: rad/s, doc: reaction-wheel rate relative to the body}
  inputs:
    - {name: tau_lat, unit: N m, range: [-tau_max, tau_max], doc: reaction-wheel motor torque}
  params:
    m1: {value: 5.5, unit: kg, range: [0, 1e3], doc: body mass at height L1}
    m2: {value: 1.5, unit: kg, range: [0, 1e3], doc: reaction-wheel mass}
    J1: {value: 0.086, unit: kg m^2, range: [0, 1e3], doc: lateral frame inertia}
    J2: {value: 0.017, unit: kg m^2, range: [1e-9, 1e3], doc: reaction-wheel inertia}
    L1: {value: 0.18, unit: m, range: [0, 1e2], doc: height of the centre of mass without the wheel}
    L2: {value: 0.316, unit: m, range: [0, 1e2], doc: reaction-wheel height}
    g: {value: 9.81, unit: m/s^2, range: [0, 1e2], doc: gravitational acceleration}
    tau_max: {value: 8, unit: N m, range: [1e-6, 1e4], doc: motor torque limit (input bound)}
  # (2.9) solved for the accelerations: theta_r'' = (c sin(theta_r) - tau)/M with
  # M = m1 L1^2 + J1 + m2 L2^2, c = (m1 L1 + m2 L2) g; (2.10): phi_rw'' = tau/J2 - theta_r''.
  derivatives:
    theta_r: dtheta_r
    dtheta_r: ((m1*L1 + m2*L2)*g*sin(theta_r) - tau_lat) * (1/(m1*L1*L1 + J1 + m2*L2*L2))
    phi_rw: dphi_rw
    dphi_rw: tau_lat*(1/J2) - ((m1*L1 + m2*L2)*g*sin(theta_r) - tau_lat) * (1/(m1*L1*L1 + J1 + m2*L2*L2))
  integrator: {method: rk4, substeps: 1}
  dt: 0.1
env:
  max_steps: 200
  init:
    theta_r: uniform(-0.2, 0.2)
  observe: [theta_r, dtheta_r, dphi_rw]
  terminate_if: abs(theta_r) > 0.6
  success_if: abs(theta_r) < 0.05
reward:
  term: meur_lateral
control:
  lqr: {q: [100, 1, 1.0e-4, 0.01], r: [1]}  # phi_rw needs a little weight: it is a pure integrator
