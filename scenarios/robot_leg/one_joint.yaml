# 000's robot leg, the simplified one-joint task (brief section 8 [S]: the hip welded
# straight, the knee alone acts), with the same two-level learner as stand_up.yaml. The
# paper used it "for basic properties"; its numbers were not retrievable.
name: robot-leg-one-joint
description: 000 robot leg stand-up with the hip locked (knee only), hierarchical RL
plant:
  type: robot_leg
  dt: 0.01
  # Ours, as stand_up.yaml: a 0.14 m foot and 5 N m torques.
  params: {hip_locked: true, foot_length: 0.14, tau2_max: 5}
env:
  max_steps: 2000
  init:
    phi: normal(pi/2, pi/180)
    knee: uniform(0, pi/180)
  define:
    hold_time: 6
    stood: t_up >= hold_time
    fallen: y_peak > 0.5 * L && Y < 0.15 * L
  observe: [theta0, theta2, dtheta0, dtheta2, Y / L]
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
  pitch_obs: 0
  joint_obs: [1]
  rate_obs: [2, 3]
  height_obs: 4
  joint_low: [0]
  joint_high: [5*pi/6]
  goal_posture: [0]
  search_step: 30
  settle_rate: 100   # ours, as stand_up.yaml (sub-goals passed in motion)
train:
  episodes: 3000
  steps: 6000000
  seeds: [0]
  eval: {every: 100000, episodes: 3}
  stop_when: {metric: train_mean_return, at_least: 1, window: 10}
