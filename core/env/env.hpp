#pragma once
// The env loop's state machine: a plant, its integrator, the scenario's formulas and the
// reward, stepped by the runner (docs/architecture.md, principle 6: the runner owns the loop).
//
// Every formula reads one VarTable holding, in this order: the states, the plant's outputs
// (PlantInfo::outputs, computed from the state after every update), the inputs (the
// applied, clipped input), the goals, the plant parameters, the defined variables,
// `prev_<name>` for each state and defined variable (values before the step), `t` [s] and
// `step`. Observations see measured states when sensors are configured. Disturbances
// (impulses at step starts, input disturbances added after clipping) act on the plant only;
// docs/scenario-format.md gives their timing.
#include <memory>
#include <string>
#include <vector>

#include "core/env/env_config.hpp"
#include "core/env/reward_term.hpp"
#include "core/expr/expression.hpp"
#include "core/expr/var_table.hpp"
#include "core/random/rng.hpp"
#include "core/sim/integrator.hpp"
#include "core/sim/plant.hpp"

namespace rlx {

struct StepResult {
  double reward = 0.0;
  bool terminated = false;  // a terminate_if formula fired
  bool truncated = false;   // max_steps reached without termination
  bool done() const { return terminated || truncated; }
};

class Env {
 public:
  // Compiles every formula; throws ConfigError("env.<key>", ...) for a bad one.
  Env(std::unique_ptr<Plant> plant, std::unique_ptr<Integrator> integrator, double dt,
      const EnvConfig& cfg);
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

  // The reward is built by rewards/ against vars(); without one the reward is 0.
  void set_reward(std::unique_ptr<RewardTerm> reward) { reward_ = std::move(reward); }
  VarTable& vars() { return vars_; }

  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return plant_->n_inputs(); }
  int n_states() const { return plant_->n_states(); }

  // Samples the initial state and goals; writes the first observation.
  void reset(Rng& rng, double* obs);
  // action in [-1, 1]^m when normalize_actions (scaled to the input bounds), else in the
  // plant's units; clipped either way. Throws IntegrationError on a solver failure or a
  // non-finite state.
  StepResult step(const double* action, Rng& rng, double* obs);
  // Input in the plant's units (scripted controllers), clipped to the input bounds.
  StepResult step_input(const double* u, Rng& rng, double* obs);
  // Discrete action sets (env.actions): the k-th input vector. Throws std::out_of_range.
  int n_discrete_actions() const { return static_cast<int>(cfg_.actions.size()); }
  StepResult step_discrete(int k, Rng& rng, double* obs);

  // Everything that evolves during an episode (state, time, every variable, sensor and
  // integrator memory), so a checkpoint can continue an episode bit for bit.
  std::vector<double> save_state() const;
  // Throws std::runtime_error if `s` was saved by an env of another layout.
  void load_state(const std::vector<double>& s);

  bool success() const;  // success_if at the current step (false when none is set)
  bool has_success() const { return has_success_; }
  bool has_error() const { return error_ != nullptr; }
  double error() const { return error_ ? error_->eval() : 0.0; }  // env.error formula now
  void action_to_input(const double* action, double* u) const;

  const Plant& plant() const { return *plant_; }
  const std::vector<double>& state() const { return x_; }
  const std::vector<double>& input() const { return u_; }
  double time() const { return t_; }
  int steps() const { return step_; }
  double dt() const { return dt_; }
  const EnvConfig& config() const { return cfg_; }
  const Integrator& integrator() const { return *integrator_; }
  // Names of the observation entries (the formulas as written).
  const std::vector<std::string>& obs_names() const { return obs_names_; }

 private:
  void write_state_slots();
  void compute_outputs();
  void evaluate_defines();
  void observe(Rng& rng, double* obs, bool first);
  // sensors_and_disturbances.cpp: sensors_ and disturbances_ from cfg_ (ConfigError on a bad
  // entry), and x_measured_ from x_ through the sensors.
  void build_sensors(const PlantInfo& info);
  void build_disturbances(const PlantInfo& info);
  void measure_states(Rng& rng, bool first);

  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Integrator> integrator_;
  double dt_;
  EnvConfig cfg_;
  std::unique_ptr<RewardTerm> reward_;

  VarTable vars_;
  // Slot addresses, cached: deque slots never move.
  std::vector<double*> state_slot_, output_slot_, input_slot_, goal_slot_, define_slot_,
      prev_state_slot_, prev_define_slot_;
  double* t_slot_ = nullptr;
  double* step_slot_ = nullptr;
  std::vector<int> init_index_;  // state index per cfg_.init entry

  std::vector<Expression> defines_;
  std::vector<Expression> terminations_;
  std::unique_ptr<Expression> success_, error_;
  bool has_success_ = false;

  // Observation: formulas over vars_, or over sensor_vars_ (a copy with measured states).
  ExpressionList observation_;
  int obs_dim_ = 0;
  std::vector<std::string> obs_names_;
  bool has_sensors_ = false;
  VarTable sensor_vars_;
  std::vector<double*> sensor_copy_from_, sensor_copy_to_;  // all non-state slots
  std::vector<double*> sensor_state_slot_, sensor_define_slot_;
  std::vector<Expression> sensor_defines_;
  struct SensorRuntime {
    int kind = 0;  // 0 gaussian, 1 encoder, 2 drop, 3 freeze
    int var = -1, velocity = -1;
    double sigma = 0, resolution = 0, probability = 0;
    int from_step = 0, until_step = 0;  // freeze: the window as step indices
    // Saved by save_state: encoder the last quantised position, drop the last sample kept,
    // freeze the frozen value.
    double memory = 0;
  };
  std::vector<SensorRuntime> sensors_;

  // Disturbances (cfg_.disturbances, in order); `drawn` is the episode's value.
  struct DisturbanceRuntime {
    bool impulse = false;
    int index = -1;                             // impulse: the state; input: the input
    int at_step = 0;                            // impulse: the step at whose start it fires
    std::vector<std::pair<int, double>> steps;  // input: (first step, value) breakpoints
    double drawn = 0;
  };
  std::vector<DisturbanceRuntime> disturbances_;
  bool has_input_disturbance_ = false;
  double input_disturbance(const DisturbanceRuntime& d) const;

  std::vector<double> x_, u_, u_command_, x_measured_;
  std::vector<double> y_;                      // the plant's outputs at x_
  std::unique_ptr<PlantWorkspace> workspace_;  // the plant's scratch for outputs (or null)
  std::vector<double> u_plant_;  // u_ plus the input disturbances, what the plant receives
  double t_ = 0.0;
  int step_ = 0;
};

}  // namespace rlx
