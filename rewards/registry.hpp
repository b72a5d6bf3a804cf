#pragma once
// Reward terms: a sorted registry of name -> factory. Each term's parameters are the
// describe() of its Schema (core/config/schema.hpp), bound to the term's params struct.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/config/schema.hpp"
#include "core/env/reward_term.hpp"
#include "core/expr/var_table.hpp"

namespace rlx {

// One node of the `reward:` tree as the scenario wrote it.
struct RewardConfig {
  std::string term;                 // registry name: "exponential", "product", "expr", ...
  OptionValues values;              // param name -> text as written
  std::vector<RewardConfig> terms;  // children of sum / product
  std::vector<double> weights;      // sum / product weights (empty = all 1)

  bool operator==(const RewardConfig&) const = default;
};

struct RewardSpec;
// `key` is the dotted path of this node in the scenario ("reward.terms[0]"), for errors.
using RewardResolve = OptionValues (*)(const OptionValues& values, const std::string& key);
using RewardFactory = std::unique_ptr<RewardTerm> (*)(const RewardConfig& cfg,
                                                      const RewardSpec& spec, VarTable& vars,
                                                      const std::string& key);

struct RewardSpec {
  std::string name;
  std::string summary;
  std::string formula;             // e.g. "r = exp(-|e|/s)"
  std::string seed;                // e.g. "001 eq. (3.6)"
  std::vector<OptionInfo> params;  // the term's Schema<...>::describe()
  bool combinator = false;         // takes `terms:` (and `weights:`)
  RewardFactory make = nullptr;
  // `values` read by the term's schema (strict: ConfigError(key + "." + name, ...)) and
  // written back, every option in schema order: the term's resolved parameters.
  RewardResolve resolve = nullptr;
};

const std::vector<RewardSpec>& reward_registry();
// Throws std::invalid_argument with the nearest valid name.
const RewardSpec& find_reward(const std::string& name);
// How messages name a term's options: "reward 'exponential'" (the `owner` of its Schema and
// of check_option_values / resolve_option_values).
std::string reward_owner(const std::string& term);

// Builds a tree; throws ConfigError(key, message) for a bad value or formula.
std::unique_ptr<RewardTerm> build_reward(const RewardConfig& cfg, VarTable& vars,
                                         const std::string& key = "reward");

}  // namespace rlx
