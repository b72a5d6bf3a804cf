// The learner registry: sorted by name (DESIGN principle 4). Each learner's file pair
// defines its `*_spec()`; learners/specs.hpp declares them.
#include "learners/registry.hpp"

#include "learners/specs.hpp"

namespace rlx {

const std::vector<LearnerSpec>& learner_registry() {
  static const std::vector<LearnerSpec> registry = {a2c_spec(), ddpg_spec(), ppo_spec(),
                                                    sac_spec(), td3_spec()};
  return registry;
}

}  // namespace rlx
