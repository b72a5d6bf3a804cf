#pragma once
// Scripted controllers that roll a plant out to check it: zero, uniform random, LQR from
// the plant's linearisation at the goal, and PD on formulas. They act in the plant's units.
#include <memory>
#include <string>

#include "core/control/controller_config.hpp"
#include "core/env/env.hpp"

namespace rlx {

class ScriptedPolicy {
 public:
  virtual ~ScriptedPolicy() = default;
  // Input for the env's current state (true state, not the observation).
  virtual void act(const Env& env, Rng& rng, double* u) = 0;
};

// name: zero | random | lqr | pd | grasp | grasp_early (the crane's scripted grasp,
// core/control/grasp_policy.hpp). Throws ConfigError("control....", ...) on a bad setting and
// std::invalid_argument for an unknown name.
std::unique_ptr<ScriptedPolicy> make_scripted_policy(const std::string& name, Env& env,
                                                     const ControlConfig& cfg);

}  // namespace rlx
