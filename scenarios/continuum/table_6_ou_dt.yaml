# 003 Table 6 under two time steps of the Ornstein-Uhlenbeck exploration noise: 0.05 s, the
# env's control period (ours, as in table_6.yaml), and 0.01 s, keras-rl's default dt (the
# paper used keras-rl and does not state it). Same rewards, budget, seeds and metrics as
# table_6.yaml; its noise_dt = 0.05 rows are table_6.yaml's trials. Each row is compared
# with the same reward at 0.05 s.
# Run: rlx sweep scenarios/continuum/table_6_ou_dt.yaml   (results: docs/reproductions.md)
name: table-6-ou-dt
description: 003 Table 6, reward functions r1-r4, OU noise time step 0.05 s vs 0.01 s
base: reach_r3_ddpg.yaml
set:
  train.episodes: 250
  train.steps: 187500  # 250 x 750: the cap when no episode reaches the goal
grid:
  reward.term: [continuum_r1, continuum_r2, continuum_r3, continuum_r4]
  learner.noise_dt: [0.05, 0.01]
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
  rows: [reward.term, learner.noise_dt]
  baseline: {learner.noise_dt: 0.05}
