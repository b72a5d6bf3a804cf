# A Furuta (rotary inverted) pendulum, a system no seed has, written as an ode plant: an arm
# turning about the vertical axis (angle theta) driven by a motor torque tau, and a uniform
# rod pivoted at the arm's tip (angle alpha, 0 upright). Lagrange's equations of the two-link
# model (T = 1/2 (Jr + mp Lr^2 + mp Lp^2/4 sin^2 alpha) theta'^2
#          - 1/2 mp Lp Lr cos(alpha) theta' alpha' + 1/2 (mp Lp^2/3) alpha'^2,
#  V = 1/2 mp g Lp cos(alpha)), viscous friction at both joints; the parameters are those of
# a Quanser QUBE-Servo 2 sized pendulum (arm 85 mm, rod 129 mm / 24 g), the torque limit our
# choice. The task: balance upright from alpha0 within +-0.1 rad and keep the arm near 0.
# docs/extending.md ("A Furuta pendulum, trained end to end") reports the SAC run.
name: furuta-ode-balance
description: Furuta pendulum as an ode plant; balance upright, arm back to 0
plant:
  type: ode
  summary: Furuta (rotary inverted) pendulum, motor torque on the arm as input
  states:
    - {name: theta, unit: rad, doc: arm angle about the vertical axis}
    - {name: alpha, unit: rad, doc: pendulum angle from upright (not wrapped)}
    - {name: dtheta, unit: rad/s, doc: arm angular velocity}
    - {name: dalpha, unit: rad/s, doc: pendulum angular velocity}
  inputs:
    - {name: tau, unit: N m, range: [-tau_max, tau_max], doc: motor torque on the arm}
  params:
    Jr: {value: 2.29e-4, unit: kg m^2, range: [1e-7, 1], doc: arm inertia about the vertical axis (0.095 kg rod of 85 mm about its end)}
    Lr: {value: 0.085, unit: m, range: [1e-3, 1], doc: arm length (axis to pendulum pivot)}
    mp: {value: 0.024, unit: kg, range: [1e-4, 10], doc: pendulum mass (uniform rod)}
    Lp: {value: 0.129, unit: m, range: [1e-3, 1], doc: pendulum length}
    Dr: {value: 5.0e-4, unit: N m s, range: [0, 1], doc: arm viscous friction}
    Dp: {value: 5.0e-5, unit: N m s, range: [0, 1], doc: pendulum viscous friction}
    g: {value: 9.81, unit: m/s^2, range: [0, 100], doc: gravitational acceleration}
    tau_max: {value: 0.05, unit: N m, range: [1e-6, 10], doc: torque limit (input bound)}
  derivatives:
    theta: dtheta
    alpha: dalpha
    # M [theta'', alpha'']^T = f with M11 = Jr + mp Lr^2 + mp Lp^2/4 sin^2(alpha),
    # M12 = -mp Lp Lr/2 cos(alpha), M22 = mp Lp^2/3, solved by Cramer's rule.
    dtheta: >-
      ((mp*Lp*Lp/3) * (tau - Dr*dtheta - 0.5*mp*Lp*Lp*sin(alpha)*cos(alpha)*dtheta*dalpha
        - 0.5*mp*Lp*Lr*sin(alpha)*dalpha*dalpha)
       + 0.5*mp*Lp*Lr*cos(alpha) * (-Dp*dalpha + 0.25*mp*Lp*Lp*sin(alpha)*cos(alpha)*dtheta*dtheta
        + 0.5*mp*g*Lp*sin(alpha)))
      / ((Jr + mp*Lr*Lr + 0.25*mp*Lp*Lp*sin(alpha)*sin(alpha)) * (mp*Lp*Lp/3)
         - sq(0.5*mp*Lp*Lr*cos(alpha)))
    dalpha: >-
      ((Jr + mp*Lr*Lr + 0.25*mp*Lp*Lp*sin(alpha)*sin(alpha))
         * (-Dp*dalpha + 0.25*mp*Lp*Lp*sin(alpha)*cos(alpha)*dtheta*dtheta
            + 0.5*mp*g*Lp*sin(alpha))
       + 0.5*mp*Lp*Lr*cos(alpha) * (tau - Dr*dtheta
         - 0.5*mp*Lp*Lp*sin(alpha)*cos(alpha)*dtheta*dalpha
         - 0.5*mp*Lp*Lr*sin(alpha)*dalpha*dalpha))
      / ((Jr + mp*Lr*Lr + 0.25*mp*Lp*Lp*sin(alpha)*sin(alpha)) * (mp*Lp*Lp/3)
         - sq(0.5*mp*Lp*Lr*cos(alpha)))
  outputs:
    energy:
      formula: >-
        0.5*(Jr + mp*Lr*Lr + 0.25*mp*Lp*Lp*sin(alpha)*sin(alpha))*dtheta*dtheta
        - 0.5*mp*Lp*Lr*cos(alpha)*dtheta*dalpha + 0.5*(mp*Lp*Lp/3)*dalpha*dalpha
        + 0.5*mp*g*Lp*cos(alpha)
      unit: J
      doc: total energy (conserved for Dr = Dp = 0, tau = 0)
  integrator: {method: dp45, rtol: 1.0e-6, atol: 1.0e-9}
  dt: 0.01
env:
  max_steps: 500
  init:
    theta: uniform(-0.2, 0.2)
    alpha: uniform(-0.1, 0.1)
    dtheta: 0
    dalpha: 0
  observe: [theta, cos(alpha), sin(alpha), dtheta, dalpha]
  terminate_if: [abs(alpha) > 0.6, abs(theta) > 2]
  success_if: abs(alpha) < 0.05 && abs(theta) < 0.1
  error: abs(alpha)
reward:
  term: expr
  formula: 1 - sq(alpha) - 0.1*sq(theta)
control:
  # For `rlx simulate --policy lqr`: upright, arm at 0.
  lqr: {q: [1, 10, 0.1, 0.1], r: [100]}
