#pragma once
// Private to scenarios/: the `reward:` tree of a scenario, each node's parameters checked
// against its term's options (RewardSpec::params) where they were written.
#include <yaml-cpp/yaml.h>

#include <string>

#include "rewards/registry.hpp"
#include "scenarios/yaml_reader.hpp"

namespace rlx::scenario_detail {

// One node (and its children) at `path` ("reward", "reward.terms[0]"). Values are kept as
// written ("pi/2"), followed by every parameter not written at its default, in schema order.
// Throws ScenarioError located at the offending key or value.
RewardConfig read_reward(Reader& r, const YAML::Node& n, const std::string& path);

}  // namespace rlx::scenario_detail
