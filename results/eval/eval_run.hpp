#pragma once
// `rlx eval CHECKPOINT`: the greedy policy of a checkpoint on the scenario stored inside
// it (with overrides, e.g. sensor noise or a fixed initial state), one row per episode.
#include <cstdint>
#include <string>
#include <vector>

#include "core/control/control_metrics.hpp"

namespace rlx {

struct EvalOptions {
  int episodes = 10;
  std::uint64_t seed = 0;  // seeds the initial states, goals and sensor noise
  std::vector<std::string> overrides;
};

struct EvalOutcome {
  // episode, return, length, success, final_error, steps_to_goal, then the control metrics
  // (ControlMetrics::names(); an empty cell where undefined).
  std::string csv;
  double mean_return = 0, std_return = 0, success_rate = -1, mean_final_error = 0;
  // Mean of final_error^2 over the episodes (001 Fig. 3.5: with env.error: x - xd, the mean
  // squared final cart-position error) and its root.
  double mean_sq_final_error = 0, rms_final_error = 0;
  double mean_length = 0;
  double mean_steps_to_goal = 0;  // first step with success_if, env.max_steps if never
  // The same mean over the episodes that reached the goal only (NaN when none did), so that
  // speed and the success rate are reported apart (003 Table 6's effectiveness).
  double mean_steps_to_goal_reached = 0;
  bool has_error = false;
  int episodes = 0;
  std::string scenario_name, learner;
  long trained_steps = 0;
  ControlMetricsSummary control;   // means over the episodes (control_metrics.hpp)
  bool has_control_error = false;  // an error signal was measured (metrics.error or env.error)
};

// Throws CheckpointError for an unreadable checkpoint and ScenarioError for bad overrides.
EvalOutcome evaluate_checkpoint(const std::string& checkpoint, const EvalOptions& opt);

}  // namespace rlx
