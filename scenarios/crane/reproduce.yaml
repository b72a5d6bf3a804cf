# 001 section 4.4: policies A and B x seeds, evaluated as the thesis reports them: success
# (log lifted 10 cm at the end of the episode) and secure success (lifted with jaw 1, jaw 2
# and the upper plate touching) on supports, on the ground (trained on supports), and success
# by fixed diameter (Figs. 4.7, 4.10). The thesis trains 25e6 steps per policy; this grid
# keeps that budget. For a short run: --set train.steps=1e6 (and say so beside the numbers).
# The sweep table gives each metric's mean over seeds with its 95 % interval; with one seed,
# the binomial interval of a rate over n episodes is about +-1.96 sqrt(p (1 - p) / n).
name: crane-reproduce
description: 001 ch. 4 policies A and B, success / secure on supports and ground, by diameter
base: policy_a.yaml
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
