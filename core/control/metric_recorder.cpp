#include "core/control/metric_recorder.hpp"

#include <algorithm>
#include <cmath>

#include "core/config_error.hpp"

namespace rlx {

namespace {

std::unique_ptr<Expression> compile_or_none(const std::string& text, VarTable& vars,
                                            const std::string& key) {
  if (text.empty()) return nullptr;
  try {
    return std::make_unique<Expression>(text, vars);
  } catch (const ExpressionError& e) {
    throw ConfigError(key, e.what());
  }
}

}  // namespace

MetricRecorder::MetricRecorder(Env& env, const ControlMetricsConfig& cfg) : env_(env), cfg_(cfg) {
  VarTable& vars = env.vars();
  // An explicit formula names its own key in messages; a default one names env's.
  error_ = compile_or_none(cfg.error.empty() ? env.config().error : cfg.error, vars,
                           cfg.error.empty() ? "env.error" : "metrics.error");
  goal_ = compile_or_none(cfg.goal.empty() ? env.config().success_if : cfg.goal, vars,
                          cfg.goal.empty() ? "env.success_if" : "metrics.goal");
  const auto& inputs = env.plant().info().inputs;
  for (const auto& [name, range] : cfg.limits) {
    const int slot = vars.find(name);
    if (slot < 0)
      throw ConfigError("metrics.limits." + name,
                        unknown_name_message("variable", name, vars.names()));
    // A named copy: clang before 16 cannot capture a structured binding in a lambda.
    const std::string& limit_name = name;
    const bool input = std::any_of(inputs.begin(), inputs.end(),
                                   [&](const auto& q) { return q.name == limit_name; });
    limits_.push_back({slot, range.first, range.second, input});
  }
}

bool MetricRecorder::outside(bool inputs) const {
  const VarTable& vars = env_.vars();
  for (const Limit& l : limits_)
    if (l.input == inputs && (vars[l.slot] < l.lo || vars[l.slot] > l.hi)) return true;
  return false;
}

void MetricRecorder::sample() {
  signal_.t.push_back(env_.time());
  if (error_) signal_.error.push_back(error_->eval());
  if (goal_) signal_.in_goal.push_back(goal_->eval() != 0.0);
  state_outside_ = outside(false);
}

void MetricRecorder::on_reset() {
  signal_ = ControlSignal{};
  sample();
}

void MetricRecorder::on_step() {
  double sq = 0.0, peak = 0.0;
  for (double u : env_.input()) {
    sq += u * u;
    peak = std::max(peak, std::abs(u));
  }
  signal_.effort.push_back(sq);
  signal_.peak.push_back(peak);
  signal_.outside_limits.push_back(state_outside_ || outside(true));
  sample();
}

ControlMetrics MetricRecorder::metrics() const {
  return compute_control_metrics(signal_, cfg_, error_ != nullptr, !limits_.empty(),
                                 goal_ != nullptr);
}

}  // namespace rlx
