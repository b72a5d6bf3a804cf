#include "core/env/env.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/config_error.hpp"
#include "core/env/plant_names.hpp"

namespace rlx {
namespace {

using env_detail::state_index;
using env_detail::state_names;

// Compiles a formula, turning a parse error into a ConfigError for `key`.
Expression compile(const std::string& text, VarTable& vars, const std::string& key) {
  try {
    return Expression(text, vars);
  } catch (const ExpressionError& e) {
    throw ConfigError(key, e.what());
  }
}

}  // namespace

Env::Env(std::unique_ptr<Plant> plant, std::unique_ptr<Integrator> integrator, double dt,
         const EnvConfig& cfg)
    : plant_(std::move(plant)), integrator_(std::move(integrator)), dt_(dt), cfg_(cfg) {
  const PlantInfo& info = plant_->info();
  if (!(dt_ > 0)) throw ConfigError("plant.dt", "the control period must be positive");
  if (cfg_.max_steps < 1) throw ConfigError("env.max_steps", "must be at least 1");
  x_.assign(info.states.size(), 0.0);
  u_.assign(info.inputs.size(), 0.0);
  u_command_ = u_;
  x_measured_ = x_;

  auto add = [&](const std::string& name, const std::string& key) {
    if (vars_.find(name) >= 0)
      throw ConfigError(
          key, "the name '" + name + "' is already used by a state, input, goal or parameter");
    return vars_.address(vars_.add(name));
  };
  for (const auto& s : info.states) state_slot_.push_back(add(s.name, "plant.type"));
  for (const auto& y : info.outputs) output_slot_.push_back(add(y.name, "plant.type"));
  y_.assign(info.outputs.size(), 0.0);
  if (!y_.empty()) workspace_ = plant_->make_workspace();
  for (const auto& in : info.inputs) input_slot_.push_back(add(in.name, "plant.type"));
  for (std::size_t i = 0; i < cfg_.goals.size(); ++i)
    goal_slot_.push_back(add(cfg_.goals[i].first, "env.goals." + cfg_.goals[i].first));
  // Plant parameters are constants in formulas (booleans as 0 / 1).
  for (const auto& [name, value] : param_numbers(*plant_))
    *add(name, "plant.params." + name) = value;
  for (const auto& [name, formula] : cfg_.define)
    define_slot_.push_back(add(name, "env.define." + name));
  for (const auto& s : info.states) prev_state_slot_.push_back(add("prev_" + s.name, "plant.type"));
  for (const auto& [name, formula] : cfg_.define)
    prev_define_slot_.push_back(add("prev_" + name, "env.define." + name));
  t_slot_ = add("t", "env");
  step_slot_ = add("step", "env");

  for (const auto& [name, dist] : cfg_.init) {
    const int idx = state_index(info, name);
    if (idx < 0) {
      const std::string near = nearest_name(name, state_names(info));
      throw ConfigError("env.init." + name,
                        "'" + name + "' is not a state of plant '" + info.name + "'" +
                            (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    init_index_.push_back(idx);
  }

  // Defined variables: each may use the ones before it.
  for (const auto& [name, formula] : cfg_.define)
    defines_.push_back(compile(formula, vars_, "env.define." + name));
  for (std::size_t i = 0; i < cfg_.terminate_if.size(); ++i)
    terminations_.push_back(compile(
        cfg_.terminate_if[i], vars_,
        "env.terminate_if" +
            (cfg_.terminate_if.size() > 1 ? "[" + std::to_string(i) + "]" : std::string())));
  if (!cfg_.success_if.empty()) {
    success_ = std::make_unique<Expression>(compile(cfg_.success_if, vars_, "env.success_if"));
    has_success_ = true;
  }
  if (!cfg_.error.empty())
    error_ = std::make_unique<Expression>(compile(cfg_.error, vars_, "env.error"));

  // Sensors measure states (observations then read the measured copy); disturbances act on
  // the plant.
  build_sensors(info);
  build_disturbances(info);
  u_plant_ = u_;

  for (std::size_t i = 0; i < cfg_.actions.size(); ++i)
    if (cfg_.actions[i].size() != info.inputs.size())
      throw ConfigError("env.actions[" + std::to_string(i) + "]",
                        "has " + std::to_string(cfg_.actions[i].size()) +
                            " values; the plant has " + std::to_string(info.inputs.size()) +
                            " inputs");
  std::vector<std::string> observe = cfg_.observe;
  if (observe.empty()) observe = state_names(info);
  obs_names_ = observe;
  VarTable* obs_table = &vars_;
  if (has_sensors_) {
    for (int i = 0; i < vars_.size(); ++i) {
      const int j = sensor_vars_.add(vars_.names()[static_cast<std::size_t>(i)]);
      sensor_copy_from_.push_back(vars_.address(i));
      sensor_copy_to_.push_back(sensor_vars_.address(j));
    }
    for (std::size_t i = 0; i < info.states.size(); ++i)
      sensor_state_slot_.push_back(sensor_vars_.address(static_cast<int>(i)));
    for (const auto& [name, formula] : cfg_.define) {
      sensor_defines_.push_back(compile(formula, sensor_vars_, "env.define." + name));
      sensor_define_slot_.push_back(sensor_vars_.address(sensor_vars_.find(name)));
    }
    obs_table = &sensor_vars_;
  }
  for (std::size_t i = 0; i < observe.size(); ++i)
    compile(observe[i], *obs_table, "env.observe[" + std::to_string(i) + "]");
  observation_ = ExpressionList(observe, *obs_table);
  obs_dim_ = observation_.size();
}

void Env::write_state_slots() {
  for (std::size_t i = 0; i < x_.size(); ++i) *state_slot_[i] = x_[i];
  *t_slot_ = t_;
  *step_slot_ = step_;
}

void Env::compute_outputs() {
  if (y_.empty()) return;
  plant_->outputs(workspace_.get(), x_.data(), y_.data());
  for (std::size_t i = 0; i < y_.size(); ++i) *output_slot_[i] = y_[i];
}

void Env::evaluate_defines() {
  for (std::size_t i = 0; i < defines_.size(); ++i) *define_slot_[i] = defines_[i].eval();
}

namespace {

// An infinite or NaN observation would reach the learner and surface as "the learner
// diverged"; the observation that caused it is the useful message.
void check_finite_observation(const double* obs, const std::vector<std::string>& names, int step,
                              double t) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!std::isfinite(obs[i]))
      throw std::runtime_error(
          fmt::format("observation {} became non-finite ({}) at step {} of the episode (t={})",
                      names[i], obs[i], step, t));
}

}  // namespace

void Env::observe(Rng& rng, double* obs, bool first) {
  if (!has_sensors_) {
    observation_.eval(obs);
    check_finite_observation(obs, obs_names_, step_, t_);
    return;
  }
  measure_states(rng, first);
  for (std::size_t i = 0; i < sensor_copy_from_.size(); ++i)
    *sensor_copy_to_[i] = *sensor_copy_from_[i];
  for (std::size_t i = 0; i < x_.size(); ++i) *sensor_state_slot_[i] = x_measured_[i];
  // Defined variables seen by observations are recomputed from the measurements.
  for (std::size_t i = 0; i < sensor_defines_.size(); ++i)
    *sensor_define_slot_[i] = sensor_defines_[i].eval();
  observation_.eval(obs);
  check_finite_observation(obs, obs_names_, step_, t_);
}

void Env::reset(Rng& rng, double* obs) {
  t_ = 0.0;
  step_ = 0;
  std::fill(x_.begin(), x_.end(), 0.0);
  std::fill(u_.begin(), u_.end(), 0.0);
  for (std::size_t i = 0; i < cfg_.init.size(); ++i)
    x_[init_index_[i]] = cfg_.init[i].second.sample(rng);
  plant_->complete_state(x_.data());
  compute_outputs();
  for (std::size_t i = 0; i < cfg_.goals.size(); ++i)
    *goal_slot_[i] = cfg_.goals[i].second.sample(rng);
  // Disturbance values are drawn after the goals, in the order listed (a constant draws nothing).
  for (std::size_t i = 0; i < disturbances_.size(); ++i)
    if (disturbances_[i].steps.empty())
      disturbances_[i].drawn = cfg_.disturbances[i].value.sample(rng);
  for (std::size_t i = 0; i < u_.size(); ++i) *input_slot_[i] = 0.0;
  write_state_slots();
  evaluate_defines();
  for (std::size_t i = 0; i < x_.size(); ++i) *prev_state_slot_[i] = x_[i];
  for (std::size_t i = 0; i < define_slot_.size(); ++i) *prev_define_slot_[i] = *define_slot_[i];
  integrator_->reset();
  observe(rng, obs, true);
}

void Env::action_to_input(const double* action, double* u) const {
  const auto& inputs = plant_->info().inputs;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const double lo = inputs[i].lo, hi = inputs[i].hi;
    double a = action[i];
    if (cfg_.normalize_actions && std::isfinite(lo) && std::isfinite(hi)) {
      a = std::clamp(a, -1.0, 1.0);
      a = lo + 0.5 * (a + 1.0) * (hi - lo);
    }
    u[i] = a;
  }
}

StepResult Env::step(const double* action, Rng& rng, double* obs) {
  action_to_input(action, u_command_.data());
  return step_input(u_command_.data(), rng, obs);
}

StepResult Env::step_input(const double* u, Rng& rng, double* obs) {
  const auto& inputs = plant_->info().inputs;
  for (std::size_t i = 0; i < u_.size(); ++i) {
    // NaN actions are a learner failure, not something to integrate.
    if (!std::isfinite(u[i]))
      throw IntegrationError("non-finite input " + inputs[i].name + " at t=" + std::to_string(t_));
    u_[i] = std::clamp(u[i], inputs[i].lo, inputs[i].hi);
    *input_slot_[i] = u_[i];
  }
  for (std::size_t i = 0; i < x_.size(); ++i) *prev_state_slot_[i] = x_[i];
  for (std::size_t i = 0; i < define_slot_.size(); ++i) *prev_define_slot_[i] = *define_slot_[i];

  // Impulses act at the start of this step, after the state at t_k was observed (and
  // recorded, with prev_<name>) and before it is integrated over [t_k, t_k+1).
  for (const auto& d : disturbances_)
    if (d.impulse && step_ == d.at_step) x_[static_cast<std::size_t>(d.index)] += d.drawn;
  // An input disturbance is an external force beside the actuator's: added after clipping,
  // and seen by the plant only (the input variables keep the controller's clipped input).
  const double* u_plant = u_.data();
  if (has_input_disturbance_) {
    u_plant_ = u_;
    for (const auto& d : disturbances_)
      if (!d.impulse) u_plant_[static_cast<std::size_t>(d.index)] += input_disturbance(d);
    u_plant = u_plant_.data();
  }

  integrator_->advance(*plant_, t_, dt_, u_plant, x_.data());
  for (std::size_t i = 0; i < x_.size(); ++i)
    if (!std::isfinite(x_[i]))
      throw IntegrationError("state " + plant_->info().states[i].name +
                             " became non-finite at t=" + std::to_string(t_ + dt_));
  t_ += dt_;
  ++step_;
  compute_outputs();
  write_state_slots();
  evaluate_defines();

  StepResult r;
  r.reward = reward_ ? reward_->evaluate() : 0.0;
  // A NaN reward would poison the learner silently; the trial is recorded as failed instead.
  if (!std::isfinite(r.reward))
    throw std::runtime_error("the reward is not finite (" + std::to_string(r.reward) +
                             ") at t=" + std::to_string(t_));
  for (const auto& term : terminations_)
    if (term.eval() != 0.0) {
      r.terminated = true;
      break;
    }
  r.truncated = !r.terminated && step_ >= cfg_.max_steps;
  observe(rng, obs, false);
  return r;
}

std::vector<double> Env::save_state() const {
  std::vector<double> s;
  s.push_back(t_);
  s.push_back(step_);
  s.insert(s.end(), x_.begin(), x_.end());
  s.insert(s.end(), u_.begin(), u_.end());
  for (int i = 0; i < vars_.size(); ++i) s.push_back(vars_[i]);
  for (const auto& sensor : sensors_) s.push_back(sensor.memory);
  for (const auto& d : disturbances_) s.push_back(d.drawn);
  const auto mem = integrator_->memory();
  s.push_back(static_cast<double>(mem.size()));
  s.insert(s.end(), mem.begin(), mem.end());
  return s;
}

void Env::load_state(const std::vector<double>& s) {
  const std::size_t fixed = 2 + x_.size() + u_.size() + static_cast<std::size_t>(vars_.size()) +
                            sensors_.size() + disturbances_.size() + 1;
  if (s.size() < fixed) throw std::runtime_error("saved env state does not match this env");
  std::size_t k = 0;
  t_ = s[k++];
  if (!(s[k] >= 0 && s[k] <= INT_MAX))  // the step counter, checked before the cast
    throw std::runtime_error("saved env state has step " + std::to_string(s[k]));
  step_ = static_cast<int>(s[k++]);
  for (auto& v : x_) v = s[k++];
  for (auto& v : u_) v = s[k++];
  for (int i = 0; i < vars_.size(); ++i) vars_[i] = s[k++];
  for (auto& sensor : sensors_) sensor.memory = s[k++];
  for (auto& d : disturbances_) d.drawn = s[k++];
  // The integrator's memory length, a count read from the checkpoint: compared as a double
  // before any cast (a NaN or negative one would make the cast undefined).
  if (s[k++] != static_cast<double>(s.size() - fixed))
    throw std::runtime_error("saved env state does not match this env");
  integrator_->set_memory(std::vector<double>(s.begin() + static_cast<std::ptrdiff_t>(k), s.end()));
}

StepResult Env::step_discrete(int k, Rng& rng, double* obs) {
  if (k < 0 || k >= n_discrete_actions())
    throw std::out_of_range("discrete action " + std::to_string(k) + " is outside [0, " +
                            std::to_string(n_discrete_actions()) + ")");
  return step_input(cfg_.actions[static_cast<std::size_t>(k)].data(), rng, obs);
}

bool Env::success() const { return success_ && success_->eval() != 0.0; }

}  // namespace rlx
