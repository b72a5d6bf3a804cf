# 003: three-section planar continuum robot reaching the fixed goal (-0.2, 0.15) from a
# random start in its task space, with reward r3 = -0.7 d (eq. 8), Euler at dt = 0.05 s
# (eq. 4) and 750 steps per episode (Table 5). The goal counts as reached at d <= 0.025 m.
name: continuum-reach-r3-ddpg
description: DDPG with Ornstein-Uhlenbeck noise on the continuum robot, 003 Tables 4 and 5, reward r3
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
# 003 Tables 4 and 5: actor 3x64 relu with tanh output, critic 3x32 relu, Adam, actor lr
# 1e-4, critic lr 3e-4, gamma 0.99, batch 128, buffer 1e6, tau 0.001, OU noise (0, 0.15,
# 0.2), 250 episodes of 750 steps.
learner:
  type: ddpg
  actor_hidden: [64, 64, 64]
  critic_hidden: [32, 32, 32]
  actor_learning_rate: 1.0e-4
  critic_learning_rate: 3.0e-4
  gamma: 0.99
  batch_size: 128
  buffer_size: 1000000
  tau: 0.001
  noise_type: ornstein_uhlenbeck
  noise_mu: 0.0
  noise_theta: 0.15
  noise_sigma: 0.2
  # Ours: the OU process steps at the env's control period, 0.05 s. 003 does not give it;
  # keras-rl's OrnsteinUhlenbeckProcess defaults to dt = 0.01, under which the noise is
  # smoother and smaller per step. table_6_ou_dt.yaml runs Table 6 under both.
  noise_dt: 0.05
train:
  steps: 187500
  seeds: [0]
  eval: {every: 18750, episodes: 10}
