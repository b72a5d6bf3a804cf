# 000's robot leg (slides 8-13; Morimoto and Doya, RAS 36, 2001) learns to stand up from
# lying on its back with the two-level learner `hierarchical`: Q(lambda) over sub-goal
# postures (pitch, hip, knee) above, Doya actor-critic modules below. The paper's parameters
# are not known: the plant's defaults and every learner constant are the brief's suggestions
# [S] (../shared/briefs/robot_leg_000.md) or ours, each documented in `rlx list plants
# robot_leg` and `rlx list learners hierarchical`; docs/reproductions.md has the verdicts.
name: robot-leg-stand-up
description: 000 robot leg stand-up from lying, hierarchical RL (Morimoto and Doya 2001)
plant:
  type: robot_leg
  dt: 0.01   # brief [S]: 10 ms control period, 1 ms physics
  # Ours, not the brief's 0.08 m and 3 N m: with those no robust stand-up from lying exists
  # (a scripted search found only chaotic ones, tests/test_robot_leg_standup.cpp); with a
  # 0.14 m foot and 5 N m a scripted stand-up stands from 19 of 20 perturbed starts and
  # survives 0.5 deg keyframe noise, and still no quasi-static path joins lying and
  # standing (docs/plants.md, robot_leg).
  params: {foot_length: 0.14, tau1_max: 5, tau2_max: 5}
env:
  max_steps: 2000   # brief [S]: a trial lasts at most 20 s
  init:
    # brief [S]: lying on the back, all links on the floor, 1 deg noise (the plant's
    # complete_state puts the body on the floor; the knee's range starts at 0).
    phi: normal(pi/2, pi/180)
    hip: normal(0, pi/180)
    knee: uniform(0, pi/180)
  define:
    hold_time: 6   # the lecture's 2 (T + 1) s with T = T_sub = 2 s (brief section 8)
    stood: t_up >= hold_time
    # brief [S]: fallen back after having risen (the head below 0.15 L after once above 0.5 L)
    fallen: y_peak > 0.5 * L && Y < 0.15 * L
  # The learner's layout (learner.pitch_obs, joint_obs, rate_obs, height_obs): pitch, the
  # joints in the inputs' order (hip tau1, knee tau2), their rates, the head height over L.
  observe: [theta0, theta1, theta2, dtheta0, dtheta1, dtheta2, Y / L]
  terminate_if: [stood, fallen]
  success_if: stood
reward:
  # The task's reward (lecture): 1 for the main goal, 0 otherwise; a fall ends the trial with
  # 0 (the brief's r_fail = 0). Ours, measured: with -1 for a fall (the brief's variant) the
  # first seed of reproduce.yaml stood up in 0 of 1,900 trials and its policy learned to stay
  # on the floor (head at 0.14-0.20 L in 6 stochastic rollouts at 3e6 steps): rising risks -1,
  # lying costs nothing. The supplementary sub-goal reward is the learner's
  # (learner.subgoal_reward).
  term: expr
  formula: "stood ? 1 : 0"
learner:
  type: hierarchical
  joint_low: [-5*pi/6, 0]      # the plant's hip_min, knee_min
  joint_high: [pi/6, 5*pi/6]   # hip_max, knee_max
  search_step: 30
  # Ours (the brief suggests 1 rad/s): a sub-goal counts as reached at any speed. No
  # quasi-static path joins lying and standing (docs/plants.md, robot_leg), so the last
  # sub-goals of a stand-up are passed in motion; with the brief's test they could never be
  # reached there. Measured over 500 trials of seed 0 on the brief's body (0.08 m foot,
  # 3 N m) with -1 for a fall: 58 trials rose above 0.5 L and fell (39 with 1 rad/s), none
  # stood in either.
  settle_rate: 100
train:
  episodes: 3000     # trials (the issue's budget; the paper: success within 750)
  steps: 6000000     # a cap: 3000 trials of at most 20 s
  seeds: [0]
  eval: {every: 100000, episodes: 3}
  # Stop once the last ten trials all stood up (each success returns exactly 1).
  stop_when: {metric: train_mean_return, at_least: 1, window: 10}
