#pragma once
// `rlx simulate`: roll a scenario's plant out under a controller (a scripted one, or the
// policy of a trained checkpoint) and record the trajectory and its control metrics, to
// check a plant or a reward before training, or to compare a trained policy with LQR from
// the same start.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/control/control_metrics.hpp"
#include "scenarios/scenario.hpp"

namespace rlx {

// The scripted controllers `--policy` accepts besides a checkpoint path.
const std::vector<std::string>& scripted_policy_names();

struct SimulateOptions {
  std::string policy = "zero";  // zero | random | lqr | pd | path to a checkpoint.safetensors
  bool stochastic = false;      // checkpoint: sample the exploration policy instead of greedy
  long steps = 0;               // 0 = env.max_steps; rollouts stop early only on termination
  std::uint64_t seed = 0;       // initial state, goals, sensor noise (and random actions)
  // When set, the trajectory CSV is handed over in pieces of about 64 KiB as the rollout
  // runs (header first) and SimulateResult::csv stays empty, so a long rollout is never held
  // in memory; when empty, the whole text is returned in SimulateResult::csv.
  std::function<void(std::string_view)> trajectory_sink;
};

struct SimulateResult {
  long steps = 0;
  double total_reward = 0.0;
  bool terminated = false;
  std::string failure;  // solver failure / non-finite state, empty when none
  // Row k: t_k, the state at t_k, the input applied on [t_k, t_k+1) (blank in the last row),
  // the reward of the step that ended at t_k (0 in the first row) and the observation at t_k.
  // Empty when SimulateOptions::trajectory_sink took it.
  std::string csv;
  std::vector<double> final_state;
  ControlMetrics metrics;  // of the rollout (the scenario's metrics: section)
  // env.success_if at the end of the rollout, as training and evaluation judge an episode
  // (1 or 0), and -1 for a scenario without success_if; `secure` likewise for a variable
  // named `secure` in env.define (the crane's grasp held by both jaws and the plate).
  int success = -1, secure = -1;
};

// Throws ScenarioError for bad settings (e.g. LQR weights of the wrong size, a policy that is
// neither a scripted controller nor a readable checkpoint of the same shape) and
// CheckpointError for a corrupt checkpoint.
SimulateResult simulate(const Scenario& s, const SimulateOptions& opt);

// units.csv beside the trajectories: `column,unit` for t, every state and input (the
// plant's units) and reward (none).
std::string trajectory_units_csv(const Scenario& s);

// metrics.csv: one row per rollout: policy, return, steps, terminated, failure, the control
// metrics (ControlMetrics::names(), empty where undefined), then success and secure (1 or 0),
// each only where the rollouts have it.
std::string simulate_metrics_csv(const std::vector<std::string>& labels,
                                 const std::vector<SimulateResult>& runs);

}  // namespace rlx
