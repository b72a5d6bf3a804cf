#pragma once
// Where two resolved scenarios differ, for messages such as --resume's refusal of a changed
// scenario ("learner.gamma is 0.99 in the checkpoint, 0.9 now").
#include <optional>
#include <string>

namespace rlx {

struct YamlDifference {
  std::string key;            // dotted path: "learner.gamma", "env.observe[2]"
  std::string first, second;  // the values as YAML text, "(absent)" when missing
};

// The first difference between YAML texts `a` and `b` (keys in a's order, then b's), or
// nullopt when they hold the same tree. Text that is no YAML counts as one scalar.
std::optional<YamlDifference> first_yaml_difference(const std::string& a, const std::string& b);

}  // namespace rlx
