#include "plants/scripted_policies.hpp"

#include <stdexcept>

#include "plants/crane/grasp_policy.hpp"

namespace rlx {

std::unique_ptr<ScriptedPolicy> make_scripted_policy(const std::string& name, Env& env,
                                                     const ControlConfig& cfg) {
  if (auto generic = make_generic_scripted_policy(name, env, cfg)) return generic;
  if (name == "grasp") return std::make_unique<GraspPolicy>(env, false);
  if (name == "grasp_early") return std::make_unique<GraspPolicy>(env, true);
  throw std::invalid_argument("unknown policy '" + name +
                              "'; expected zero, random, lqr, pd, grasp or grasp_early");
}

}  // namespace rlx
