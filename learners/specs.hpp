#pragma once
// One spec function per learner, each defined in its own learners/<name>.cpp.
#include "learners/registry.hpp"

namespace rlx {

LearnerSpec a2c_spec();
LearnerSpec a2c_meur_spec();
LearnerSpec ddpg_spec();
LearnerSpec dqn_spec();
LearnerSpec dqn_continuous_spec();
LearnerSpec hierarchical_spec();
LearnerSpec lspi_spec();
LearnerSpec ppo_spec();
LearnerSpec q_learning_spec();
LearnerSpec reinforce_spec();
LearnerSpec sac_spec();
LearnerSpec sarsa_spec();
LearnerSpec td3_spec();
LearnerSpec td_rbf_spec();

}  // namespace rlx
