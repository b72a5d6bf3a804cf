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

// name: zero | random | lqr | pd; nullptr for another name. Throws ConfigError("control....",
// ...) on a bad setting. A plant's own controllers (the crane's grasp) live with the plant;
// plants/scripted_policies.hpp lists them all by name.
std::unique_ptr<ScriptedPolicy> make_generic_scripted_policy(const std::string& name, Env& env,
                                                             const ControlConfig& cfg);

}  // namespace rlx
