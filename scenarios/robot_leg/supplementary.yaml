# 000's stand-up with and without the supplementary sub-goal reward (E4 of the brief):
# learner.subgoal_reward 0.5 (the default, "progress" form) against 0, and the brief's
# literal "height" form. 10 seeds each.
name: robot-leg-supplementary
description: 000 robot leg stand-up, supplementary sub-goal reward on, off, height form
base: stand_up.yaml
zip:
  - learner.subgoal_reward: [0.5, 0, 0.5]
    learner.subgoal_reward_form: [progress, progress, height]
seeds: 10
metrics:
  - train.first_success_episode
  - train.streak10_episode
  - train.successful_episodes
  - eval.success_rate
table:
  rows: [learner.subgoal_reward, learner.subgoal_reward_form]
  baseline: {learner.subgoal_reward: 0.5, learner.subgoal_reward_form: progress}
