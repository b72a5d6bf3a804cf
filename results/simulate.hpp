#pragma once
// `rlx simulate`: roll a scenario's plant out under a scripted controller and record the
// trajectory, to check a plant, a reward or an integrator before training on it.
#include <cstdint>
#include <string>

#include "scenarios/scenario.hpp"

namespace rlx {

struct SimulateOptions {
  std::string policy = "zero";  // zero | random | lqr | pd
  long steps = 0;               // 0 = env.max_steps; rollouts stop early only on termination
  std::uint64_t seed = 0;
};

struct SimulateResult {
  long steps = 0;
  double total_reward = 0.0;
  bool terminated = false;
  std::string failure;  // solver failure / non-finite state, empty when none
  // Row k: t_k, the state and observation at t_k, the input applied on [t_k, t_k+1) (blank
  // in the last row) and the reward of the step that ended at t_k (0 in the first row).
  std::string csv;
  std::vector<double> final_state;
};

// Throws ScenarioError for bad settings (e.g. LQR weights of the wrong size).
SimulateResult simulate(const Scenario& s, const SimulateOptions& opt);

}  // namespace rlx
