// The learner registry, sorted by name. Each learner's file pair
// defines its `*_spec()`; learners/specs.hpp declares them.
#include "learners/registry.hpp"

#include "learners/specs.hpp"

namespace rlx {

const std::vector<LearnerSpec>& learner_registry() {
  static const std::vector<LearnerSpec> registry = {
      a2c_spec(),   a2c_meur_spec(), ddpg_spec(),       dqn_spec(),       dqn_continuous_spec(),
      lspi_spec(),  ppo_spec(),      q_learning_spec(), reinforce_spec(), sac_spec(),
      sarsa_spec(), td3_spec(),      td_rbf_spec()};
  return registry;
}

}  // namespace rlx
