# The second row of issue 29: scenarios/crane/reproduce.yaml (the faithful row, SB3's PPO
# defaults with 2 x 256) plus four PPO settings of ours, none of them the thesis's, chosen
# from the faithful run's diagnostics (updates.csv; docs/reproductions.md, crane). In the
# faithful run the policy std fell from 1.0 to 0.37 (A) and 0.33 (B) by 0.8e6 steps and to
# 0.15-0.2 by 2.5e6, while the greedy evaluations sat on the open-jaws plateau (return 1092);
# with that std, approx KL per update rose to 0.03-0.05 with clip fractions of 0.35-0.44
# (SB3's usual 0.01-0.02 and 0.1-0.2), and at 4.5e6 steps one update of B reached a KL of
# 5.3 (clip fraction 0.79), after which its greedy episodes ended early (mean length 360).
#  - learner.ent_coef 0.01: an entropy bonus (SB3's default is 0), so the std does not
#    collapse before the grapple has found the log;
#  - learner.target_kl 0.02: SB3's early stop of the epochs once approx KL passes 1.5 x 0.02,
#    against the runaway updates;
#  - learner.normalize_obs true: SB3's VecNormalize on observations, whose scales differ by
#    an order of magnitude (l_r 5-7 m, angles of a fraction of a radian);
#  - learner.gamma 0.995: a horizon of about 200 steps, the time the scripted grasp needs from
#    entering the epsilon ball to the lift (steps 111-176 to 207-451); 0.99 sees about 100.
# 001 section 4.4: policies A and B x seeds, evaluated as the thesis reports them: success
# (log lifted 10 cm at the end of the episode) and secure success (lifted with jaw 1, jaw 2
# and the upper plate touching) on supports, on the ground (trained on supports), and success
# by fixed diameter (Figs. 4.7, 4.10). The thesis trains 25e6 steps per policy; this grid
# keeps that budget. For a short run: --set train.steps=1e6 (and say so beside the numbers).
# The sweep table gives each metric's mean over seeds with its 95 % interval; with one seed,
# the binomial interval of a rate over n episodes is about +-1.96 sqrt(p (1 - p) / n).
name: crane-reproduce-tuned
description: 001 ch. 4 policies A and B with four PPO settings of ours (entropy bonus, target KL, observation normalisation, gamma 0.995)
base: policy_a.yaml
set:
  learner.ent_coef: 0.01
  learner.target_kl: "0.02"
  learner.normalize_obs: true
  learner.gamma: 0.995
zip:   # Table 4.6: what policy B changes against A
  - env.define.g_zoff: ["0.5", "0.125 + d / 2"]
    reward.terms[3].s_t: [0, 0.5]
    reward.terms[4].w_l: [10, 5]
seeds: 1
metrics:
  - {name: success, evaluate: {episodes: 100, seed: 1}, value: success_rate}
  - {name: secure, evaluate: {episodes: 100, seed: 1, set: {env.success_if: secure}}, value: success_rate}
  - {name: success_ground, evaluate: {episodes: 100, seed: 1, set: {plant.params.supports: false}}, value: success_rate}
  - {name: secure_ground, evaluate: {episodes: 100, seed: 1, set: {plant.params.supports: false, env.success_if: secure}}, value: success_rate}
  - {name: success_d20, evaluate: {episodes: 20, seed: 2, set: {env.init.d: 0.2}}, value: success_rate}
  - {name: success_d30, evaluate: {episodes: 20, seed: 2, set: {env.init.d: 0.3}}, value: success_rate}
  - {name: success_d40, evaluate: {episodes: 20, seed: 2, set: {env.init.d: 0.4}}, value: success_rate}
  - {name: success_d50, evaluate: {episodes: 20, seed: 2, set: {env.init.d: 0.5}}, value: success_rate}
  - {name: success_d60, evaluate: {episodes: 20, seed: 2, set: {env.init.d: 0.6}}, value: success_rate}
  - {name: success_d70, evaluate: {episodes: 20, seed: 2, set: {env.init.d: 0.7}}, value: success_rate}
  - {name: success_d80, evaluate: {episodes: 20, seed: 2, set: {env.init.d: 0.8}}, value: success_rate}
table:
  rows: env.define.g_zoff
