#pragma once
// The explicit, sorted list of learners with every hyperparameter documented. Names and
// defaults follow Stable-Baselines3 so an RL Zoo hyperparameter file carries over.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/config/registry.hpp"
#include "core/config/schema.hpp"
#include "core/config_error.hpp"
#include "core/learn/learner.hpp"

namespace rlx {

// The `learner:` section as written: type plus name -> value text (lists as "[64, 64]").
struct LearnerConfig {
  std::string type;
  std::vector<std::pair<std::string, std::string>> values;

  bool operator==(const LearnerConfig&) const = default;
};

struct LearnerSpec;
using LearnerFactory = std::unique_ptr<Learner> (*)(const LearnerConfig& cfg,
                                                    const LearnerContext& ctx, Rng& rng);

struct LearnerSpec {
  std::string name;
  std::string summary;
  std::string source;              // paper / reference implementation followed
  bool continuous_actions = true;  // false: needs a discrete action set
  bool on_policy = false;          // true: may use n_envs > 1
  // updates.csv records every updates_every-th update unless train.updates_every says
  // otherwise: 1 for learners that update once per rollout or episode, 100 for those that
  // update at (nearly) every env step, so a 1e6-step run writes about 1e4 rows.
  int updates_every = 1;
  std::vector<OptionInfo> params;  // the learner's Schema::describe()
  LearnerFactory make = nullptr;
};

const std::vector<LearnerSpec>& learner_registry();
// Throws std::invalid_argument naming the nearest valid learner.
const LearnerSpec& find_learner(const std::string& name);

// Runs `fn` (e.g. an initialiser or activation lookup by name) and turns the
// std::invalid_argument it throws into ConfigError("learner.<key>", ...), so the CLI can
// point at the line of that hyperparameter.
template <class Fn>
auto keyed(const std::string& key, Fn fn) {
  try {
    return fn();
  } catch (const std::invalid_argument& e) {
    throw ConfigError("learner." + key, e.what());
  }
}

// Checks every written value against the spec (unknown names with a suggestion, types,
// ranges); throws ConfigError("learner.<name>", ...).
void validate_learner_config(const LearnerConfig& cfg);

}  // namespace rlx
