# 001 Fig. 3.5: PPO (SB3 defaults, balance_ppo.yaml) on the balance-and-position task with
# the eight r_x shapes of Fig. 3.5c, 1e5 env steps, "3 trainings per shape, best policy
# kept", metric: the mean squared final cart-position error w.r.t. xd over 1,000 evaluation
# episodes. Thesis: 5 of the 6 continuous shapes reach an average accuracy below 1 cm; the
# smooth exponentials (quadratic argument) are outperformed by their non-smooth
# counterparts (linear argument) and by the linear decays; for the sparse rewards the
# threshold is crucial (too small a band: an exploration problem).
#
# The thesis gives neither the scales nor the thresholds; ours (docs/reproductions.md):
#   exp_linear             exp(-|e|/1)                      eq. (3.6) as written
#   exp_quadratic          exp(-(e/1)^2)
#   exp_linear_scaled      0.1 + 0.9 exp(-|e|/0.1)          "scaled ... offset of 0.1"
#   exp_quadratic_scaled   0.1 + 0.9 exp(-(e/0.1)^2)
#   linear                 max(0, 1 - |e|/1.3)              s_x of Table 3.3
#   linear_squared         max(0, 1 - |e|/1.3)^2            eq. (3.2)
#   sparse_5cm             1 if |e| <= 0.05 m, else 0
#   sparse_5mm             1 if |e| <= 0.005 m, else 0      the band too small to be found
# with e = x - xd (rewards.md: the offset form keeps the peak at 1). The shape's label is the
# scenario description (a zip key that changes nothing else). Evaluation: 1,000 episodes
# from the training distribution (seed 1; the thesis does not give its evaluation starts);
# env.error is |x - xd| at the episode end, so mean_sq_final_error is the thesis's metric
# and rms_final_error its root ("average accuracy", compared with 1 cm).
# Deviation from balance_ppo.yaml, per Table 3.2: xd drawn in [-0.65, 0.65].
# Run: rlx sweep scenarios/cartpole/fig_3_5.yaml --jobs 2 --out sweeps/fig_3_5
name: fig-3-5
description: 001 Fig. 3.5, PPO with eight r_x shapes, final position MSE over 1000 episodes
base: balance_ppo.yaml
set:
  env.goals.xd: uniform(-0.65, 0.65)
  env.error: abs(x - xd)
  train.steps: 100000
  train.eval: {every: 10000, episodes: 10}
zip:
  - description: [exp_linear, exp_quadratic, exp_linear_scaled, exp_quadratic_scaled, linear,
                  linear_squared, sparse_5cm, sparse_5mm]
    reward:
      - {term: exponential, error: x - xd, scale: 1, argument: linear}
      - {term: exponential, error: x - xd, scale: 1, argument: quadratic}
      - {term: exponential, error: x - xd, scale: 0.1, argument: linear, offset: 0.1}
      - {term: exponential, error: x - xd, scale: 0.1, argument: quadratic, offset: 0.1}
      - {term: linear_decay, error: x - xd, scale: 1.3}
      - {term: linear_decay, error: x - xd, scale: 1.3, power: 2}
      - {term: sparse, error: x - xd, threshold: 0.05}
      - {term: sparse, error: x - xd, threshold: 0.005}
seeds: 3
metrics:
  - name: final_mse   # m^2
    evaluate: {episodes: 1000, seed: 1}
    value: mean_sq_final_error
  - name: final_rms   # m
    evaluate: {episodes: 1000, seed: 1}
    value: rms_final_error
  - eval.mean_return
  - eval.mean_length   # 500 = the pendulum never fell in the final evaluation
table:
  rows: description
  best: {by: final_mse, pick: min}
