# 003: three-section planar continuum robot reaching the fixed goal (-0.2, 0.15) from a
# random start in its task space, with reward r3 = -0.7 d (eq. 8), Euler at dt = 0.05 s
# (eq. 4) and 750 steps per episode (Table 5). The goal counts as reached at d <= 0.025 m.
name: continuum-reach-r3
description: Continuum robot reaching with r3 = -0.7 d, 003 eq. (8)
plant:
  type: continuum3
  integrator: {method: euler, substeps: 1}
  dt: 0.05
env:
  max_steps: 750
  init:
    kappa1: uniform(4, 16)
    kappa2: uniform(4, 16)
    kappa3: uniform(4, 16)
  goals:
    x_goal: -0.2
    y_goal: 0.15
  define:
    d: sqrt((x - x_goal)^2 + (y - y_goal)^2)
  observe: [x, y, x_goal, y_goal]
  terminate_if: d <= 0.025
  success_if: d <= 0.025
reward:
  term: continuum_r3
