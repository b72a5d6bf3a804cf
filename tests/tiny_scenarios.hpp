#pragma once
// Two small scenarios (the plant, env and reward sections, without learner: or train:) that
// tests train on: one per action kind, with 100-step episodes.

namespace rlx::test {

// Gymnasium Pendulum-v1's twin: obs [cos(theta), sin(theta), omega], |omega| <= 8, continuous
// torque.
inline constexpr const char* kTinyPendulumYaml = R"(plant:
  type: pendulum_gym
env:
  max_steps: 100
  init:
    theta: uniform(-pi, pi)
    omega: uniform(-1, 1)
  observe: [cos(theta), sin(theta), omega]
reward:
  term: gym_pendulum
)";

// Gymnasium CartPole-v1's twin with two actions (push left, push right); the box is Barto et
// al.'s (x and angle limits).
inline constexpr const char* kTinyCartPoleYaml = R"(plant:
  type: cartpole_gym
  integrator: {method: euler, substeps: 1}
  dt: 0.02
env:
  max_steps: 100
  init:
    x: uniform(-0.05, 0.05)
    x_dot: uniform(-0.05, 0.05)
    theta: uniform(-0.05, 0.05)
    theta_dot: uniform(-0.05, 0.05)
  observe: [x, x_dot, theta, theta_dot]
  actions: [-10, 10]
  terminate_if: [abs(x) > 2.4, abs(theta) > 12*2*pi/360]
reward:
  term: expr
  formula: "1"
)";

}  // namespace rlx::test
