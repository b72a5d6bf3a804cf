# 003 Table 6: the four reward functions (6)-(9) for DDPG on the three-section continuum
# robot (Tables 4 and 5: scenarios/continuum/reach_r3_ddpg.yaml), 250 training episodes of
# at most 750 steps each (an episode ends when the tip is within 0.025 m of the goal).
#   effectiveness score  mean steps to reach the goal over 10 tests after training (lower
#                        is better). The paper says every agent passed all 10 tests, so its
#                        score is a speed; ours is reported as two columns: the mean over
#                        the tests that reached the goal (steps_to_goal) and the share that
#                        did (test_success_rate). effectiveness_capped, the mean with a failed
#                        test counted as 750 steps, is kept as a labelled extra.
#   training time        wall seconds of training (the paper: 14 to 24 minutes on a GPU)
#   successful episodes  training episodes that reached the goal, out of 250
# Paper: r1 414.5 / 22.37 min / 96; r2 541.7 / 23.60 min / 77; r3 201.5 / 17.60 min / 140;
#        r4 575.3 / 14.35 min / 185 (one training each).
# Run: rlx sweep scenarios/continuum/table_6.yaml   (results: docs/reproductions.md)
name: table-6
description: 003 Table 6, reward functions r1-r4 for DDPG on the continuum robot
base: reach_r3_ddpg.yaml
set:
  train.episodes: 250
  train.steps: 187500  # 250 x 750: the cap when no episode reaches the goal
grid:
  reward.term: [continuum_r1, continuum_r2, continuum_r3, continuum_r4]
seeds: 10
metrics:
  - name: steps_to_goal
    evaluate: {episodes: 10, seed: 0}
    value: mean_steps_to_goal_reached
  - name: test_success_rate
    evaluate: {episodes: 10, seed: 0}
    value: success_rate
  - name: effectiveness_capped
    evaluate: {episodes: 10, seed: 0}
    value: mean_steps_to_goal
  - train.successful_episodes
  - train.episodes
  - train.wall_s
table:
  rows: reward.term
  baseline: {reward.term: continuum_r3}
