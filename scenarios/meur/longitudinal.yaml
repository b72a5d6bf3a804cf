# 002: pitch axis of the MEUR unicycle (wheeled inverted pendulum, eqs. 2.18-2.24), RK4 at
# 0.1 s, torque limit 1.25 N m, reward (3.20); the thesis's fixed test start is
# (theta_p, dtheta_p, phi_dw, dphi_dw) = (0.2, 0, 5, 0).
name: meur-longitudinal
description: MEUR pitch balance on the drive wheel, 002 eqs. (2.20)-(2.24), reward (3.20)
plant:
  type: meur_longitudinal
  params: {linear: false}
  integrator: {method: rk4, substeps: 1}
  dt: 0.1
env:
  max_steps: 200
  init:
    theta_p: uniform(-0.2, 0.2)
  goals:
    phi_dp: 0
  observe: [theta_p, dtheta_p, phi_dw, dphi_dw]
  terminate_if: abs(theta_p) > 0.6
  success_if: abs(theta_p) < 0.05
reward:
  term: meur_longitudinal
control:
  lqr: {q: [100, 1, 1, 1], r: [10], sampled: true}  # dt = 0.1 s is not small against 1/10.6 s
