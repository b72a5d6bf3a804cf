#pragma once
// One spec function per learner, each defined in its own learners/<name>.cpp.
#include "learners/registry.hpp"

namespace rlx {

LearnerSpec a2c_spec();
LearnerSpec ddpg_spec();
LearnerSpec ppo_spec();
LearnerSpec sac_spec();
LearnerSpec td3_spec();

}  // namespace rlx
