#pragma once
// The `env:` section of a scenario: how episodes start, what the agent sees, when they end.
#include <string>
#include <utility>
#include <vector>

#include "core/random/distribution.hpp"

namespace rlx {

// A sensor model applied to the measured copy of the state before observations are formed.
// gaussian and encoder measure the true state; the faults drop and freeze act on the measured
// value the sensors listed before them left (docs/scenario-format.md, "Sensor faults").
struct SensorConfig {
  std::string type;         // "gaussian" | "encoder" | "drop" | "freeze"
  std::string variable;     // state name the sensor measures (a position, for an encoder)
  double sigma = 0.0;       // gaussian: standard deviation, in the variable's unit
  double resolution = 0.0;  // encoder: quantisation step, in the variable's unit
  std::string velocity;     // encoder: state name replaced by the differentiated quantised position
  double probability = 0.0;  // drop: chance per step that the sample is lost (the last is held)
  double from = 0.0;         // freeze: the measurement stays at its value at `from` [s] ...
  double until = 0.0;        // ... up to and including `until` [s]

  bool operator==(const SensorConfig&) const = default;
};

// An external disturbance acting on the plant (docs/scenario-format.md, "Disturbances").
struct DisturbanceConfig {
  std::string type;      // "impulse" | "input"
  std::string variable;  // impulse: the state that jumps by `value` (a velocity: a push)
  double at = 0.0;       // impulse: time [s]; fires at the first step boundary t_k >= at
  std::string input;     // input: the plant input the disturbance is added to (after clipping)
  // impulse: the jump, in the variable's unit; input: a constant offset, in the input's unit.
  // Drawn once per episode at reset. Unused (empty) when `steps` is given.
  Distribution value;
  // input: piecewise constant (time [s], value) breakpoints, times increasing; the value
  // before the first breakpoint is 0.
  std::vector<std::pair<double, double>> steps;

  bool operator==(const DisturbanceConfig&) const = default;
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
  std::vector<DisturbanceConfig> disturbances;
  // true: actions are given in [-1, 1] and scaled to the plant's input bounds.
  bool normalize_actions = true;
  // A discrete action set for value-based learners: each entry is one input vector in the
  // plant's units (e.g. [[-10], [10]] for a push left or right). Empty = continuous actions.
  std::vector<std::vector<double>> actions;

  bool operator==(const EnvConfig&) const = default;
};

}  // namespace rlx
