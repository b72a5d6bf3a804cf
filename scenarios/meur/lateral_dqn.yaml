# 002 section 4.2: DQN (the thesis's form, learner dqn_continuous) on the MEUR roll axis.
# Plant, integrator and observation as scenarios/meur/lateral.yaml (eq. 3.7: the network sees
# theta_r, dtheta_r, dphi_rw and the torque). The thesis evaluates from (0.2, 0, 0, 0):
#   rlx eval DIR/seed0/checkpoint.safetensors --set env.init.theta_r=0.2
name: meur-lateral-dqn
description: MEUR roll balance, 002 DQN (Q(s, a) network, golden-section greedy action)
plant:
  type: meur_lateral
  params: {linear: false}
  integrator: {method: rk4, substeps: 1}
  dt: 0.1
env:
  max_steps: 200  # 20 s at 0.1 s (ours: the thesis gives no episode length)
  init:
    theta_r: uniform(-0.2, 0.2)
  observe: [theta_r, dtheta_r, dphi_rw]
  terminate_if: abs(theta_r) > 0.6  # ours: the thesis gives no termination rule
  success_if: abs(theta_r) < 0.05
# Reward (3.21) plus a constant 1 per step. The thesis's cumulative rewards are positive
# (~3000, Tables 4.7-4.11) while (3.21) alone is a sum of penalties; with penalties only,
# falling over (termination) would END the penalties and look attractive to any learner.
reward:
  sum:
    - {term: meur_lateral}
    - {term: expr, formula: "1"}
# 002 Table 4.12 (DQN, lateral model), and what each entry is here:
#   hidden layers 2 x 100, relu          -> hidden, activation
#   exploration rate 1, decay 0.98, min 0.01 -> exploration_initial_eps/_decay/_final_eps
#   learning rate 0.2                    -> alpha (eq. 3.1's rate in the target; Adam keeps
#                                           its Keras default learning_rate 1e-3)
#   discount factor 0.9                  -> gamma
#   2000 experiences per training step   -> memory_window (validation split 0.3)
#   batch size 128, 200 epochs           -> batch_size, epochs
#   Xavier initialisation                -> init: glorot_uniform
#   golden-section stop 0.05 (N m)       -> golden_tol 0.05 / 8 N m = 0.00625 (normalised)
#   MAE loss, Adam                       -> loss: mae
learner:
  type: dqn_continuous
  hidden: [100, 100]
  activation: relu
  init: glorot_uniform
  alpha: 0.2
  gamma: 0.9
  exploration_initial_eps: 1.0
  exploration_decay: 0.98
  exploration_final_eps: 0.01
  memory_window: 2000
  validation_split: 0.3
  batch_size: 128
  epochs: 200
  loss: mae
  golden_tol: 0.00625
train:
  steps: 20000  # 100 episodes of 200 steps (the thesis's 100 training steps) if none falls
  seeds: [0]
  eval: {every: 2000, episodes: 5}
