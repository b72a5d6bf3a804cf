// The learner registry, sorted by name. Each learner's file pair
// defines its `*_spec()`; learners/specs.hpp declares them.
#include "learners/registry.hpp"

#include "learners/specs.hpp"

namespace rlx {

const std::vector<LearnerSpec>& learner_registry() {
  static const std::vector<LearnerSpec> registry = {
      a2c_spec(),   a2c_meur_spec(), ddpg_spec(),       dqn_spec(),       dqn_continuous_spec(),
      hierarchical_spec(),
      lspi_spec(),  ppo_spec(),      q_learning_spec(), reinforce_spec(), sac_spec(),
      sarsa_spec(), td3_spec(),      td_rbf_spec()};
  return registry;
}

const LearnerSpec& find_learner(const std::string& name) {
  return find_registered(learner_registry(), name, "learner",
                         [](const LearnerSpec& s) { return s.name; });
}

void validate_learner_config(const LearnerConfig& cfg) {
  const LearnerSpec* spec = nullptr;
  try {
    spec = &find_learner(cfg.type);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("learner.type", e.what());
  }
  check_option_values(spec->params, cfg.values, "learner", "learner " + cfg.type);
}

}  // namespace rlx
