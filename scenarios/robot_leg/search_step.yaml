# 000's stand-up, the upper level's search step (E3 of the brief): Delta = 15, 30, 45, 60 deg
# (the brief's [S] range; the paper's values were not retrievable), 10 seeds each. The
# paper: the hierarchical learner is less sensitive to it than the non-hierarchical one;
# rlx's flat baseline has no search step (docs/reproductions.md says how that is read).
name: robot-leg-search-step
description: 000 robot leg stand-up, hierarchical learner, search step 15-60 deg
base: stand_up.yaml
grid:
  learner.search_step: [15, 30, 45, 60]
seeds: 10
metrics:
  - train.first_success_episode
  - train.streak10_episode
  - train.successful_episodes
  - eval.success_rate
table:
  rows: learner.search_step
  baseline: {learner.search_step: 30}
