#pragma once
// Private to scenarios/: the --set "dotted.key=value" overrides, applied to the YAML tree
// before validation so that an overridden value gets exactly the checks a written one gets.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace rlx::scenario_detail {

// Applies each override in order (a later one wins). The value is parsed as YAML, so lists
// and mappings work ("learner.hidden=[64, 64]"). Missing mapping keys are created; list
// elements are addressed as key[i] and must exist. Returns the canonical dotted path of
// each override ("reward.terms[0].scale"). Throws ScenarioError naming the override.
std::vector<std::string> apply_overrides(YAML::Node root,
                                         const std::vector<std::string>& overrides);

}  // namespace rlx::scenario_detail
