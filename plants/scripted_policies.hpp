#pragma once
// Every scripted controller of `rlx simulate --policy NAME`, by name: the generic ones of
// core/control/scripted_policy.hpp (zero, random, lqr, pd) and those a plant brings (the
// crane's grasp and grasp_early, plants/crane/grasp_policy.hpp). The list lives in plants/
// because it names plants' controllers, and core never includes a plant.
#include <memory>
#include <string>

#include "core/control/scripted_policy.hpp"

namespace rlx {

// name: zero | random | lqr | pd | grasp | grasp_early. Throws ConfigError("control....", ...)
// on a bad setting and std::invalid_argument for an unknown name.
std::unique_ptr<ScriptedPolicy> make_scripted_policy(const std::string& name, Env& env,
                                                     const ControlConfig& cfg);

}  // namespace rlx
