# 002: roll axis of the MEUR unicycle (reaction-wheel pendulum, eqs. 2.9-2.14), RK4 at
# 0.1 s as the thesis integrates it, torque limit 8 N m, reward (3.21) on normalised states.
name: meur-lateral
description: MEUR roll balance with the reaction wheel, 002 eqs. (2.9)-(2.14), reward (3.21)
plant:
  type: meur_lateral
  params: {linear: false}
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
