#pragma once
// Shared building blocks of the reward terms: compiled formulas with fast paths, and the
// errors a user should see when a term's formula does not compile. A term reads its
// parameters with its own Schema (core/config/schema.hpp). Used at build time only, except
// Formula::eval, which runs every step.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/config/schema.hpp"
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

// A value of parameter `param` of the node at `key` ("reward.terms[0]") is wrong:
// ConfigError(key + "." + param, message).
ConfigError param_error(const std::string& key, const std::string& param,
                        const std::string& message);

// Formula `text`, the value of parameter `param` of the node at `key`; a bad formula or an
// unknown name is param_error(key, param, ...).
Formula compile_formula(const std::string& text, VarTable& vars, const std::string& key,
                        const std::string& param);
// The same formula over the previous step's values (see rename_to_prev). Throws param_error
// when no name in it has a prev_ twin, since the "previous" value would then equal the
// current one.
Formula compile_prev_formula(const std::string& text, VarTable& vars, const std::string& key,
                             const std::string& param);

// Lower bound of a number that must be > 0: the schema's ranges are closed, and for doubles
// v >= denorm_min is v > 0.
inline constexpr double kPositive = std::numeric_limits<double>::denorm_min();

// RewardSpec::resolve of a term whose parameters are P, described by `schema()`.
template <class P, Schema<P> (*schema)()>
OptionValues resolve_with(const OptionValues& values, const std::string& key) {
  const Schema<P> s = schema();
  return s.write(s.read(values, key));
}

}  // namespace rlx::reward_detail
