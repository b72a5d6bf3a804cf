#pragma once
// Samples an env during an episode for the control metrics (core/control/control_metrics.hpp):
// the error, goal and limit formulas of the scenario's `metrics:` section, evaluated on the
// true state (not the sensors' measurements) at every control instant.
#include <memory>
#include <string>
#include <vector>

#include "core/control/control_metrics.hpp"
#include "core/env/env.hpp"
#include "core/expr/expression.hpp"

namespace rlx {

class MetricRecorder {
 public:
  // Compiles the formulas against env.vars(); throws ConfigError("metrics.<key>", ...) for
  // a bad formula or an unknown limit variable. `env` must outlive the recorder.
  MetricRecorder(Env& env, const ControlMetricsConfig& cfg);

  void on_reset();  // after Env::reset: starts an episode with the sample at t_0
  void on_step();   // after every Env::step*: the interval just run and the sample at its end
  ControlMetrics metrics() const;
  bool has_error() const { return error_ != nullptr; }

 private:
  struct Limit {
    int slot;
    double lo, hi;
    bool input;  // inputs are checked over the interval they are applied, states at its start
  };
  void sample();
  bool outside(bool inputs) const;

  Env& env_;
  ControlMetricsConfig cfg_;
  std::unique_ptr<Expression> error_, goal_;
  std::vector<Limit> limits_;
  ControlSignal signal_;
  bool state_outside_ = false;  // the state limits at the last sample
};

}  // namespace rlx
