#pragma once
// Shared building blocks of the reward terms: reading a term's parameters (with the errors
// a user should see) and compiled formulas with fast paths. Used at build time only, except
// Formula::eval, which runs every step.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/config_error.hpp"
#include "core/expr/expression.hpp"
#include "core/expr/var_table.hpp"
#include "rewards/registry.hpp"

namespace rlx::reward_detail {

// Angle folded into (-pi, pi], the same convention as the `wrap` formula function.
inline double wrap_pi(double a) {
  double r = std::remainder(a, 2.0 * M_PI);
  if (r <= -M_PI) r += 2.0 * M_PI;
  return r;
}

// A formula compiled once. A bare variable name reads its slot directly and a constant
// ("0", "-pi/2") is folded, so the common cases cost no parser call per step.
class Formula {
 public:
  Formula() = default;
  // Throws ExpressionError for a bad formula or an unknown name.
  Formula(const std::string& text, VarTable& vars);

  double eval() const {
    if (slot_) return *slot_;
    if (expr_) return expr_->eval();
    return constant_;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  const double* slot_ = nullptr;  // VarTable slots never move (deque), so this stays valid
  double constant_ = 0.0;
  std::optional<Expression> expr_;
};

// `text` with every whole identifier that has a `prev_<id>` twin in `vars` renamed to it:
// "sqrt((x - x_goal)^2)" -> "sqrt((prev_x - x_goal)^2)" when only prev_x exists. Numbers
// (including exponents such as 1e-3) and names without a twin are left as written.
// `renamed` (optional) receives how many identifiers were renamed.
std::string rename_to_prev(const std::string& text, const VarTable& vars, int* renamed = nullptr);

// The values one node of the reward tree gave, checked against its spec: the constructor
// rejects unknown parameter names (naming the nearest valid one) and children or weights
// on a term that is not a combinator. Every getter throws ConfigError(key + "." + param).
class Params {
 public:
  Params(const RewardConfig& cfg, const RewardSpec& spec, const std::string& key);

  // The text written for `name`, or the spec's default; throws if it is required and absent.
  const std::string& text(const std::string& name) const;
  double number(const std::string& name) const;
  double positive(const std::string& name) const;      // > 0
  double non_negative(const std::string& name) const;  // >= 0
  bool flag(const std::string& name) const;            // 0 or 1
  // One of `choices`; the error lists them and the nearest.
  std::string choice(const std::string& name, const std::vector<std::string>& choices) const;
  Formula formula(const std::string& name, VarTable& vars) const;
  // The same formula over the previous step's values (see rename_to_prev). Throws when no
  // name in it has a prev_ twin, since the "previous" value would then equal the current one.
  Formula prev_formula(const std::string& name, VarTable& vars) const;

  ConfigError error(const std::string& name, const std::string& message) const;
  const std::string& key() const { return key_; }

 private:
  const RewardParam& spec_param(const std::string& name) const;

  const RewardConfig& cfg_;
  const RewardSpec& spec_;
  std::string key_;
};

}  // namespace rlx::reward_detail
