# 000's stand-up (E1 and E6 of the brief): hierarchical vs flat, trials to the first stand-up
# and to ten in a row over 10 seeds (the paper: "within 750 trials in simulation").
# docs/reproductions.md has the verdicts.
name: robot-leg-reproduce
description: 000 robot leg stand-up, hierarchical vs flat, 10 seeds, 3000 trials
base: stand_up.yaml
grid:
  learner.hierarchy: [true, false]
seeds: 10
metrics:
  - train.first_success_episode
  - train.streak10_episode
  - train.successful_episodes
  - train.episodes
  - eval.success_rate
table:
  rows: learner.hierarchy
  baseline: {learner.hierarchy: false}
