# 002 section 4.1: DQN (the thesis's form, learner dqn_continuous) on the MEUR pitch axis.
# Plant and integrator as scenarios/meur/longitudinal.yaml; the network sees eq. (3.6):
# theta_p, dtheta_p, phi_dw, dphi_dw and the torque. The thesis's test start is
# (0.2, 0, 5, 0) with the set point phi_dw = 0:
#   rlx eval DIR/seed0/checkpoint.safetensors --set env.init.theta_p=0.2 --set env.init.phi_dw=5
name: meur-longitudinal-dqn
description: MEUR pitch balance and positioning, 002 DQN (Q(s, a) network, golden section)
plant:
  type: meur_longitudinal
  params: {linear: false}
  integrator: {method: rk4, substeps: 1}
  dt: 0.1
env:
  max_steps: 200  # 20 s at 0.1 s (ours: the thesis gives no episode length)
  init:
    theta_p: uniform(-0.2, 0.2)
    phi_dw: uniform(-5, 5)
  goals:
    phi_dp: 0
  observe: [theta_p, dtheta_p, phi_dw, dphi_dw]
  terminate_if: abs(theta_p) > 0.6  # ours: the thesis gives no termination rule
  success_if: abs(theta_p) < 0.05
  error: abs(phi_dw - phi_dp)  # distance to the set point at the episode end (rlx eval)
# Reward (3.20); its distance term R_d = 1 - |phi_dp - phi_dw| / c keeps the per-step reward
# positive near the set point, so falling (termination) is not attractive.
reward:
  term: meur_longitudinal
# 002 Table 4.6 (DQN, longitudinal model), and what each entry is here:
#   hidden layers 2 x 100, relu          -> hidden, activation
#   exploration rate 1, decay 0.97, min 0.01 -> exploration_initial_eps/_decay/_final_eps
#   learning rate 0.3                    -> alpha (eq. 3.1's rate in the target; Adam keeps
#                                           its Keras default learning_rate 1e-3)
#   discount factor 0.9                  -> gamma
#   2000 experiences per training step   -> memory_window (validation split 0.3)
#   batch size 128, 100 epochs           -> batch_size, epochs
#   Xavier initialisation                -> init: glorot_uniform
#   golden-section stop 0.05 (N m)       -> golden_tol 0.05 / 1.25 N m = 0.04 (normalised)
#   MAE loss, Adam                       -> loss: mae
learner:
  type: dqn_continuous
  hidden: [100, 100]
  activation: relu
  init: glorot_uniform
  alpha: 0.3
  gamma: 0.9
  exploration_initial_eps: 1.0
  exploration_decay: 0.97
  exploration_final_eps: 0.01
  memory_window: 2000
  validation_split: 0.3
  batch_size: 128
  epochs: 100
  loss: mae
  golden_tol: 0.04
train:
  steps: 20000  # 100 episodes of 200 steps (the thesis's 100 training steps) if none falls
  seeds: [0]
  eval: {every: 2000, episodes: 5}
