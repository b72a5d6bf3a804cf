# 001 section 3.3.2 and Figs. 3.6-3.9: SAC, "reduced to two hidden layers with 128 neurons",
# SB3 defaults otherwise, on the combined reward (3.5) r = r_x r_theta (swingup.yaml: random
# full-state start, od in {-1, +1}, xd per Table 3.2 in [-0.65, 0.65]), trained noise-free
# and fully observed. The trained policy is then run from the thesis's test: x = -0.5 m,
# pendulum hanging (theta = pi), command xd = 0.5 m, od = +1 (swing up and move 1 m):
#   Fig. 3.6  no quantisation noise: reaches the target
#   Fig. 3.7  encoder quantisation, velocities by differentiating the quantised positions:
#             the acceleration command is very noise-sensitive (upright especially), extra
#             cart motion, target still reached
#   Fig. 3.8  the real cart (hardware; not reproducible here)
#   Fig. 3.9  a push on the pendulum: strong -> drops and swings up on the other side with
#             its momentum; weak -> recovers without falling
# Unstated, so ours (docs/reproductions.md): training budget 2e5 steps; encoder resolutions
# 4096 counts/rev for theta and 0.1 mm for x (SEEDS.md); the push = an impulse on omega at
# t = 6 s (after the swing-up), weak 2 rad/s, strong 8 rad/s (an unactuated pendulum needs
# omega >= 7.7 rad/s from upright to go over: 0.5 (m a^2 + J) omega^2 = 2 m g a).
# Measured (docs/reproductions.md, December 2026): of seeds 0-2 only seed 0 stays upright
# from the test start (12.4 cm short of xd); with the encoders none does. Seed 0 recovers
# from 0.5 and 1 rad/s without falling, goes over once at 1.5 to 4 rad/s and three times at
# 8 rad/s, and balances again 1.8 to 3.4 s later (rlx simulate scan, commands in the docs).
# env.error and env.success_if below only report (training does not use them). The
# *_push_success metrics need |x - xd| < 5 cm at t = 10 s, which these policies miss even
# unpushed: read the trajectories, not those two columns.
# Run: rlx sweep scenarios/cartpole/fig_3_6_9.yaml --jobs 2 --out sweeps/fig_3_6_9
# then the trajectories of one trained policy (docs/reproductions.md lists the commands):
#   rlx simulate scenarios/cartpole/swingup.yaml --policy 'sweeps/fig_3_6_9/trials/s000_learning_rate=3.0e-4/seed0/checkpoint.safetensors' \
#     --set env.init.x=-0.5 --set env.init.theta=pi --set env.goals.xd=0.5 --set env.goals.od=1 \
#     [--set 'env.sensors=[...]'] [--set 'env.disturbances=[...]'] --out traj.csv
name: fig-3-6-9
description: 001 Figs. 3.6-3.9, SAC 2x128 on reward (3.5); fixed test with quantisation and pushes
base: swingup.yaml
set:
  learner: {type: sac, hidden: [128, 128]}
  env.goals.xd: uniform(-0.65, 0.65)
  env.error: abs(x - xd)
  env.success_if: abs(x - xd) < 0.05 && abs(wrap(theta)) < 0.1
  train.steps: 200000
  train.eval: {every: 10000, episodes: 10}
grid:
  learner.learning_rate: [3.0e-4]   # SB3's default; one setting (a grid needs one key)
seeds: 3
metrics:
  - eval.mean_return
  - name: clean_return          # Fig. 3.6
    evaluate:
      episodes: 1
      set: {env.init.x: -0.5, env.init.v: 0, env.init.theta: pi, env.init.omega: 0,
            env.goals.xd: 0.5, env.goals.od: 1}
    value: mean_return
  - name: clean_final_error     # |x - xd| at t = 10 s [m]
    evaluate:
      episodes: 1
      set: {env.init.x: -0.5, env.init.v: 0, env.init.theta: pi, env.init.omega: 0,
            env.goals.xd: 0.5, env.goals.od: 1}
    value: mean_final_error
  - name: clean_steps_to_goal   # first step with |x - xd| < 5 cm and |theta| < 0.1 rad
    evaluate:
      episodes: 1
      set: {env.init.x: -0.5, env.init.v: 0, env.init.theta: pi, env.init.omega: 0,
            env.goals.xd: 0.5, env.goals.od: 1}
    value: mean_steps_to_goal
  - name: quantized_final_error # Fig. 3.7
    evaluate:
      episodes: 1
      set: {env.init.x: -0.5, env.init.v: 0, env.init.theta: pi, env.init.omega: 0,
            env.goals.xd: 0.5, env.goals.od: 1,
            env.sensors: [{type: encoder, variable: theta, resolution: 2*pi/4096, velocity: omega},
                          {type: encoder, variable: x, resolution: 1.0e-4, velocity: v}]}
    value: mean_final_error
  - name: quantized_effort      # integral of u^2 dt [(m/s^2)^2 s]: the noisy acceleration
    evaluate:
      episodes: 1
      set: {env.init.x: -0.5, env.init.v: 0, env.init.theta: pi, env.init.omega: 0,
            env.goals.xd: 0.5, env.goals.od: 1,
            env.sensors: [{type: encoder, variable: theta, resolution: 2*pi/4096, velocity: omega},
                          {type: encoder, variable: x, resolution: 1.0e-4, velocity: v}]}
    value: mean_effort
  - name: clean_effort
    evaluate:
      episodes: 1
      set: {env.init.x: -0.5, env.init.v: 0, env.init.theta: pi, env.init.omega: 0,
            env.goals.xd: 0.5, env.goals.od: 1}
    value: mean_effort
  - name: weak_push_success     # upright on target at t = 10 s after omega += 2 rad/s at 6 s
    evaluate:
      episodes: 1
      set: {env.init.x: -0.5, env.init.v: 0, env.init.theta: pi, env.init.omega: 0,
            env.goals.xd: 0.5, env.goals.od: 1,
            env.disturbances: [{type: impulse, variable: omega, at: 6, value: 2}]}
    value: success_rate
  - name: strong_push_success   # the same after omega += 8 rad/s
    evaluate:
      episodes: 1
      set: {env.init.x: -0.5, env.init.v: 0, env.init.theta: pi, env.init.omega: 0,
            env.goals.xd: 0.5, env.goals.od: 1,
            env.disturbances: [{type: impulse, variable: omega, at: 6, value: 8}]}
    value: success_rate
