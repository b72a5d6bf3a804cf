#pragma once
// Reward terms: a sorted registry of name -> factory with every parameter documented.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/env/reward_term.hpp"
#include "core/expr/var_table.hpp"

namespace rlx {

struct RewardParam {
  // number: constant expression ("0.1", "pi/2"); expression: formula over the VarTable;
  // text: one of the words listed in `doc` (e.g. exponential's `argument`).
  enum class Kind { number, expression, text };
  std::string name;
  Kind kind = Kind::number;
  std::string default_value;  // "" = required
  std::string doc;
};

// One node of the `reward:` tree as the scenario wrote it.
struct RewardConfig {
  std::string term;  // registry name: "exponential", "product", "expr", ...
  std::vector<std::pair<std::string, std::string>> values;  // param name -> text as written
  std::vector<RewardConfig> terms;                          // children of sum / product
  std::vector<double> weights;                              // sum / product weights (empty = all 1)
};

struct RewardSpec;
// `key` is the dotted path of this node in the scenario ("reward.terms[0]"), for errors.
using RewardFactory = std::unique_ptr<RewardTerm> (*)(const RewardConfig& cfg,
                                                      const RewardSpec& spec, VarTable& vars,
                                                      const std::string& key);

struct RewardSpec {
  std::string name;
  std::string summary;
  std::string formula;  // e.g. "r = exp(-|e|/s)"
  std::string seed;     // e.g. "001 eq. (3.6)"
  std::vector<RewardParam> params;
  bool combinator = false;  // takes `terms:` (and `weights:`)
  RewardFactory make = nullptr;
};

const std::vector<RewardSpec>& reward_registry();
// Throws std::invalid_argument with the nearest valid name.
const RewardSpec& find_reward(const std::string& name);

// Builds a tree; throws ConfigError(key, message) for a bad value or formula.
std::unique_ptr<RewardTerm> build_reward(const RewardConfig& cfg, VarTable& vars,
                                         const std::string& key = "reward");

}  // namespace rlx
