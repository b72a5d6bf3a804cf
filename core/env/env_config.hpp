#pragma once
// The `env:` section of a scenario: how episodes start, what the agent sees, when they end.
#include <string>
#include <utility>
#include <vector>

#include "core/random/distribution.hpp"

namespace rlx {

// A sensor model applied to the measured copy of the state before observations are formed.
struct SensorConfig {
  std::string type;         // "gaussian" | "encoder"
  std::string variable;     // state name the sensor measures (a position, for an encoder)
  double sigma = 0.0;       // gaussian: standard deviation, in the variable's unit
  double resolution = 0.0;  // encoder: quantisation step, in the variable's unit
  std::string velocity;     // encoder: state name replaced by the differentiated quantised position

  bool operator==(const SensorConfig&) const = default;
};

struct EnvConfig {
  int max_steps = 1000;  // episode length cap (truncation)
  // Initial state per episode: state name -> distribution; unnamed states start at 0.
  std::vector<std::pair<std::string, Distribution>> init;
  // Goal variables sampled per episode (e.g. xd, od), usable in every formula.
  std::vector<std::pair<std::string, Distribution>> goals;
  // Derived variables, evaluated in order after every state update: name -> formula.
  std::vector<std::pair<std::string, std::string>> define;
  std::vector<std::string> observe;       // formulas; empty = every state
  std::vector<std::string> terminate_if;  // episode ends when any is non-zero
  std::string success_if;                 // optional: success when non-zero at episode end
  std::string error;  // optional: distance to the goal, reported at episode end (rlx eval)
  std::vector<SensorConfig> sensors;
  // true: actions are given in [-1, 1] and scaled to the plant's input bounds.
  bool normalize_actions = true;
  // A discrete action set for value-based learners: each entry is one input vector in the
  // plant's units (e.g. [[-10], [10]] for a push left or right). Empty = continuous actions.
  std::vector<std::vector<double>> actions;

  bool operator==(const EnvConfig&) const = default;
};

}  // namespace rlx
