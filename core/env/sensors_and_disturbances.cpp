// The env's sensor models and disturbances (env.sensors, env.disturbances;
// docs/scenario-format.md): built from the config and checked against the plant, the
// measurement of the states each observation reads, and the input disturbance of a step.
// Their times are placed on the control step grid here.
#include <climits>
#include <cmath>
#include <string>

#include "core/config_error.hpp"
#include "core/env/env.hpp"
#include "core/env/plant_names.hpp"

namespace rlx {
namespace {

using env_detail::input_names;
using env_detail::state_index;
using env_detail::state_names;

// Times of disturbances and faults are placed on the step grid t_k = k dt with a tolerance
// of 1e-9 dt, so that `at: 2.0` with dt = 0.02 means k = 100 however 100 * 0.02 rounds.
constexpr double kGridTolerance = 1e-9;

// The first k with t_k >= t.
int first_step_at_or_after(double t, double dt) {
  const double k = std::ceil(t / dt - kGridTolerance);
  if (!(k > 0)) return 0;
  return k >= INT_MAX ? INT_MAX : static_cast<int>(k);
}

// The last k with t_k <= t.
int last_step_at_or_before(double t, double dt) {
  const double k = std::floor(t / dt + kGridTolerance);
  if (k < 0) return -1;
  return k >= INT_MAX ? INT_MAX : static_cast<int>(k);
}

}  // namespace

void Env::build_sensors(const PlantInfo& info) {
  for (std::size_t i = 0; i < cfg_.sensors.size(); ++i) {
    const auto& sc = cfg_.sensors[i];
    const std::string key = "env.sensors[" + std::to_string(i) + "]";
    SensorRuntime rt;
    rt.var = state_index(info, sc.variable);
    if (rt.var < 0)
      throw ConfigError(key + ".variable", "'" + sc.variable + "' is not a state" +
                                               did_you_mean(sc.variable, state_names(info)));
    if (sc.type == "gaussian") {
      rt.kind = 0;
      rt.sigma = sc.sigma;
    } else if (sc.type == "encoder") {
      rt.kind = 1;
      rt.resolution = sc.resolution;
      if (!(rt.resolution > 0)) throw ConfigError(key + ".resolution", "must be positive");
      if (!sc.velocity.empty()) {
        rt.velocity = state_index(info, sc.velocity);
        if (rt.velocity < 0)
          throw ConfigError(key + ".velocity", "'" + sc.velocity + "' is not a state");
      }
    } else if (sc.type == "drop") {
      rt.kind = 2;
      rt.probability = sc.probability;
      if (!(sc.probability >= 0 && sc.probability <= 1))
        throw ConfigError(key + ".probability", "must be in [0, 1]");
    } else if (sc.type == "freeze") {
      rt.kind = 3;
      if (!(sc.from >= 0)) throw ConfigError(key + ".from", "must be >= 0");
      if (!(sc.until >= sc.from)) throw ConfigError(key + ".until", "must be >= from");
      rt.from_step = first_step_at_or_after(sc.from, dt_);
      rt.until_step = last_step_at_or_before(sc.until, dt_);
    } else {
      throw ConfigError(key + ".type", "unknown sensor '" + sc.type +
                                           "'; expected gaussian, encoder, drop or freeze");
    }
    sensors_.push_back(rt);
  }
  has_sensors_ = !sensors_.empty();
}

void Env::build_disturbances(const PlantInfo& info) {
  for (std::size_t i = 0; i < cfg_.disturbances.size(); ++i) {
    const auto& dc = cfg_.disturbances[i];
    const std::string key = "env.disturbances[" + std::to_string(i) + "]";
    DisturbanceRuntime rt;
    if (dc.type == "impulse") {
      rt.impulse = true;
      rt.index = state_index(info, dc.variable);
      if (rt.index < 0)
        throw ConfigError(key + ".variable", "'" + dc.variable + "' is not a state" +
                                                 did_you_mean(dc.variable, state_names(info)));
      if (!(dc.at >= 0)) throw ConfigError(key + ".at", "must be >= 0");
      if (dc.value.args.empty()) throw ConfigError(key + ".value", "is required");
      rt.at_step = first_step_at_or_after(dc.at, dt_);
    } else if (dc.type == "input") {
      const auto inputs = input_names(info);
      for (std::size_t j = 0; j < inputs.size(); ++j)
        if (inputs[j] == dc.input) rt.index = static_cast<int>(j);
      if (rt.index < 0)
        throw ConfigError(key + ".input",
                          "'" + dc.input + "' is not an input" + did_you_mean(dc.input, inputs));
      if (dc.steps.empty() == dc.value.args.empty())
        throw ConfigError(key, "needs exactly one of value and steps");
      for (std::size_t j = 0; j < dc.steps.size(); ++j) {
        if (!(dc.steps[j].first >= 0) || (j > 0 && !(dc.steps[j].first > dc.steps[j - 1].first)))
          throw ConfigError(key + ".steps[" + std::to_string(j) + "]",
                            "times must be >= 0 and increasing");
        rt.steps.emplace_back(first_step_at_or_after(dc.steps[j].first, dt_), dc.steps[j].second);
      }
      has_input_disturbance_ = true;
    } else {
      throw ConfigError(key + ".type",
                        "unknown disturbance '" + dc.type + "'; expected impulse or input");
    }
    disturbances_.push_back(std::move(rt));
  }
}

void Env::measure_states(Rng& rng, bool first) {
  x_measured_ = x_;
  for (auto& s : sensors_) {
    if (s.kind == 0) {
      x_measured_[s.var] = x_[s.var] + s.sigma * rng.normal();
    } else if (s.kind == 1) {
      // Encoder (001 section 3.3.2): the position is quantised and the velocity is the
      // backward difference of quantised positions, which amplifies the quantisation noise.
      const double q = s.resolution * std::round(x_[s.var] / s.resolution);
      x_measured_[s.var] = q;
      if (s.velocity >= 0) x_measured_[s.velocity] = first ? 0.0 : (q - s.memory) / dt_;
      s.memory = q;
    } else if (s.kind == 2) {
      // Dropped sample: the previous sample is held. The first sample of an episode always
      // arrives; p = 0 and p = 1 draw nothing (so p = 0 is exactly the fault-free sensor).
      const bool lost =
          !first && s.probability > 0 && (s.probability >= 1 || rng.uniform01() < s.probability);
      if (lost) {
        x_measured_[s.var] = s.memory;
      } else {
        s.memory = x_measured_[s.var];
      }
    } else {
      // Frozen sensor: the measurement at the window's first step is held to its last.
      if (step_ == s.from_step) {
        s.memory = x_measured_[s.var];
      } else if (step_ > s.from_step && step_ <= s.until_step) {
        x_measured_[s.var] = s.memory;
      }
    }
  }
}

double Env::input_disturbance(const DisturbanceRuntime& d) const {
  if (d.steps.empty()) return d.drawn;
  double v = 0.0;
  for (const auto& [first, value] : d.steps)
    if (step_ >= first) v = value;
  return v;
}

}  // namespace rlx
