# Doya's (2000) continuous actor-critic (learner td_rbf) on his torque-limited pendulum
# swing-up (seed 000): m = 1, l = 1, g = 9.81, mu = 0.01, |u| <= 5 N m < m g l, so the
# pendulum must be pumped up in several swings. Reward cos(theta) (Doya's r), 20 s
# episodes, each starting at rest at a uniformly random angle as in Doya's trials.
# Observation [wrap(theta), omega]: the angle is periodic in the RBF grid (rbf_periodic: [0]).
# Success (issue 4): |wrap(theta)| < 0.3 rad for the whole last 10 s of the episode; `worst`
# tracks the largest |wrap(theta)| seen after t = 10 s.
name: pendulum-swingup-td-rbf
description: Doya's pendulum swing-up (5 N m) with the td_rbf actor-critic, r = cos(theta)
plant:
  type: pendulum
  dt: 0.02
env:
  max_steps: 1000
  init:
    theta: uniform(-pi, pi)
    omega: 0
  define:
    worst: "t > 10 ? max(prev_worst, abs(wrap(theta))) : 0"
  observe: [wrap(theta), omega]
  success_if: t > 10 && worst < 0.3
reward:
  term: expr
  formula: cos(theta)
learner:
  type: td_rbf
  rbf_centres: [15, 15]
  rbf_low: [-pi, -8]
  rbf_high: [pi, 8]
  rbf_periodic: [0]
  tau: 1
  lambda: 0.8
  critic_learning_rate: 0.1
  actor_learning_rate: 0.5
  noise_sigma: 0.5
train:
  steps: 300000
  seeds: [0, 1, 2]
  eval: {every: 20000, episodes: 10}
