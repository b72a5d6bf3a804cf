# 001 chapter 4: a forestry crane grasps a 4 m log of random diameter lying on two support
# bars (MuJoCo plant `crane`). Policy A of Table 4.6: constant target offset g_zoff = 0.5 m,
# the upper-plate contact not rewarded (s_t = 0), w_l = 10. docs/plants.md (crane) lists
# what the thesis leaves open and how rlx reads it.
name: crane-policy-a
description: Forestry-crane log grasp, 001 ch. 4 policy A (Table 4.6), log on supports
plant:
  type: crane
  dt: 0.05   # not in the thesis: 1000 steps = 50 s
env:
  max_steps: 1000   # section 4.3.2
  init:
    # Table 4.3 (the log) and Table 4.4 (the joints; q1 is the +-10 deg offset rand(), the
    # plant adds pi/2 - l_theta0: plant.params.q1_from_log). Ours: plant.params.start_over_log
    # (default true) replaces q2, q3, q5 by the pose that puts the wrist over the log with the
    # jaw tines 0.1 m above its top, the thesis's "above the log in close proximity"
    # (docs/plants.md); false: the values below as given.
    d: uniform(0.2, 0.8)
    l_r0: uniform(5, 7)
    l_theta0: uniform(-0.26, 0.26)
    l_phi0: uniform(-pi/2, pi/2)
    q1: uniform(-0.17453292519943295, 0.17453292519943295)
    q2: 0.31
    q3: 0.79
    q4: 0.25
    q5: 0.47
    q6: pi/2
    q7: pi/2
    q8: 1
  define:
    g_zoff: 0.5   # Table 4.6, policy A
    # Relative pose (4.5), with the target point g_zoff BELOW the wrist (the prose; the
    # printed "+ g_zoff" would put it above) and delta_phi folded into [-pi/2, pi/2].
    delta_x: g_x - l_x
    delta_y: g_y - l_y
    delta_z: g_z - g_zoff - l_z
    delta_phi: wrap(2 * (g_phi - l_phi)) / 2
    delta: sqrt(delta_x^2 + delta_y^2 + delta_z^2 + delta_phi^2)
    log_distance: sqrt((g_x - l_x)^2 + (g_y - l_y)^2 + (g_z - l_z)^2)
    lifted: l_z > l_z0 + 0.1   # success: the log lifted 10 cm (section 4.4)
    secure: lifted && t1 && t2 && t3   # ... with jaw 1, jaw 2 and the upper plate touching
  # Table 4.5: 8 joints, the log's 4D pose, the relative 4D pose.
  observe: [q1, q2, q3, q4, q5, q6, q7, q8, l_r, l_theta, l_z, l_phi,
            delta_x, delta_y, delta_z, delta_phi]
  # Section 4.3.2: a joint beyond its Table 4.1 range by more than 0.01, or the log more than
  # 8 m from the grapple. The arm's servo references and stops (q1-q4) lie
  # plant.params.limit_margin (0.05) past the range, so driving a joint into its limit ends the
  # episode; the jaws and the passive q5, q6 end it only by overshooting MuJoCo's soft stops.
  terminate_if:
    - q1 < -3.72 || q1 > 3.72 || q2 < -1.21 || q2 > 1.57 || q3 < -0.92 || q3 > 4.61
    - q4 < -0.01 || q4 > 4.48 || q5 < -1.58 || q5 > 1.58 || q6 < -0.8 || q6 > 2.37
    - q8 < -0.01 || q8 > 3.01
    - log_distance > 8
  success_if: lifted   # at the end of the episode (no termination on success)
reward:
  # (4.7): r = r_c + r_d + r_o + r_t + r_l, Table 4.6 policy A.
  term: sum
  terms:
    - {term: crane_rc, value: 0.1}
    - {term: crane_rd, w_d: 1, s_d: 4}
    - {term: crane_ro, w_o: 1, s_o: 3, epsilon: 0.5}
    - {term: crane_rt, w_t: 1, s_t: 0, epsilon: 0.5}
    - {term: crane_rl, w_l: 10, s_l: 0.1}
# PPO (section 4.4): two hidden layers of 256, Stable-Baselines3 defaults otherwise (an
# assumption: chapter 4 names only PPO, Adam and the network). The thesis trains 25e6 steps.
learner:
  type: ppo
  hidden: [256, 256]
train:
  steps: 25000000
  seeds: [0]
  eval: {every: 250000, episodes: 20}
