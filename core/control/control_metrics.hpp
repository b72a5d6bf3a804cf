#pragma once
// Classical control metrics of one episode (docs/evaluation.md has the formulas): settling
// time, overshoot, rise time, steady-state error, IAE / ISE / ITAE of an error signal, the
// control effort and peak input, time outside a set of limits, time to reach a goal.
//
// The signal is sampled at the control instants t_0 < t_1 < ... < t_N; the input u_k is held
// over [t_k, t_k+1) (zero-order hold), so integrals of the input are exact sums and
// integrals of the error use the trapezoidal rule; crossing times are interpolated linearly
// between samples.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/config/schema.hpp"

namespace rlx {

// The `metrics:` section of a scenario.
struct ControlMetricsConfig {
  std::string error;  // formula of the signed error; empty = env.error
  enum class Band { relative, absolute } band_kind = Band::relative;
  double band = 0.02;          // settling band: |e| <= band * |e(t_0)| (relative) or <= band
  double steady_window = 0.1;  // fraction of the last samples averaged for the steady state
  // Constraint set: variable -> [lo, hi]; the time any of them is outside counts.
  std::vector<std::pair<std::string, std::pair<double, double>>> limits;
  std::string goal;  // formula, non-zero inside the goal set; empty = env.success_if

  bool operator==(const ControlMetricsConfig&) const = default;
};

// The scalar options (the `limits:` map is read by the loader on its own).
const Schema<ControlMetricsConfig>& control_metrics_schema();

// One episode's samples. error[k] and in_goal[k] at t[k]; effort[k], peak[k] and
// outside_limits[k] describe the interval [t_k, t_k+1) (the state at t_k, the input u_k held
// over it), so they have one entry less than t.
struct ControlSignal {
  std::vector<double> t, error;
  std::vector<double> effort;  // sum_i u_i(t_k)^2
  std::vector<double> peak;    // max_i |u_i(t_k)|
  std::vector<std::uint8_t> outside_limits, in_goal;
};

constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

// NaN (written as an empty CSV cell) marks a metric that is undefined for the episode:
// no error signal, a zero initial error (no step to respond to), never settled, never
// risen, never in the goal set.
struct ControlMetrics {
  double settling_time = kUndefined;  // [s] from t_0
  double overshoot = kUndefined;      // [%] of |e(t_0)|
  double rise_time = kUndefined;      // [s] 10 % to 90 % of the step
  double steady_state_error = kUndefined;
  double iae = kUndefined, ise = kUndefined, itae = kUndefined;
  double effort = 0.0;                 // integral of sum_i u_i^2 dt
  double peak_input = 0.0;             // max over the episode of max_i |u_i|
  double violation_time = kUndefined;  // [s]; NaN when no limits are set
  double time_to_goal = kUndefined;    // [s] first t_k in the goal set
  // Whether settling and reaching the goal were measured at all (an error signal with a
  // non-empty band; a goal formula): NaN above then means "never".
  bool settling_measured = false, goal_measured = false;

  // Names in output order (eval.csv, simulate's metrics.csv, sweep fields mean_<name>).
  static const std::vector<std::string>& names();
  std::vector<double> values() const;
};

// Means over episodes, aligned with ControlMetrics::names(). A metric undefined in an
// episode is left out of its mean, except the two times to a goal: an episode that never
// settles or never reaches the goal set counts with its duration (the steps_to_goal rule of
// rlx eval: failures count as the budget), so a mean ranks controllers honestly. `defined`
// counts the episodes where each was defined; a mean over none is NaN.
struct ControlMetricsSummary {
  std::vector<double> mean;
  std::vector<int> defined;
};
ControlMetricsSummary summarize_control_metrics(const std::vector<ControlMetrics>& episodes,
                                                const std::vector<double>& durations);

// `has_error`, `has_limits`, `has_goal` say which parts of `s` are meaningful.
ControlMetrics compute_control_metrics(const ControlSignal& s, const ControlMetricsConfig& cfg,
                                       bool has_error, bool has_limits, bool has_goal);

}  // namespace rlx
