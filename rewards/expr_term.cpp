// A reward written as a formula in the scenario.
#include <memory>
#include <string>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

class ExprTerm final : public RewardTerm {
 public:
  explicit ExprTerm(Formula f) : f_(std::move(f)) {}
  double evaluate() const override { return f_.eval(); }

 private:
  Formula f_;
};

struct ExprParams {
  std::string formula;
};

Schema<ExprParams> expr_schema() {
  Schema<ExprParams> s(reward_owner("expr"));
  s.expression("formula", &ExprParams::formula,
               "formula over states, inputs, goals, parameters, defined variables, prev_<name> "
               "(previous step's state or defined variable), t and step; muParser syntax plus "
               "pi, wrap(a), clip(v, lo, hi), sq(v)",
               true);
  return s;
}

std::unique_ptr<RewardTerm> make_expr(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                      const std::string& key) {
  const ExprParams p = expr_schema().read(cfg.values, key);
  return std::make_unique<ExprTerm>(compile_formula(p.formula, vars, key, "formula"));
}

}  // namespace

RewardSpec expr_spec() {
  return {.name = "expr",
          .summary = "any formula over the env's variables",
          .formula = "r = formula",
          .seed = "(none: user-defined)",
          .params = expr_schema().describe(),
          .make = &make_expr,
          .resolve = &resolve_with<ExprParams, expr_schema>};
}

}  // namespace rlx::reward_detail
