// A reward written as a formula in the scenario.
#include <memory>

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

std::unique_ptr<RewardTerm> make_expr(const RewardConfig& cfg, const RewardSpec& spec,
                                      VarTable& vars, const std::string& key) {
  const Params p(cfg, spec, key);
  return std::make_unique<ExprTerm>(p.formula("formula", vars));
}

}  // namespace

RewardSpec expr_spec() {
  return {"expr",
          "any formula over the env's variables",
          "r = formula",
          "(none: user-defined)",
          {{"formula", RewardParam::Kind::expression, "",
            "formula over states, inputs, goals, parameters, defined variables, prev_<name> "
            "(previous step's state or defined variable), t and step; muParser syntax plus "
            "pi, wrap(a), clip(v, lo, hi), sq(v)"}},
          false,
          &make_expr};
}

}  // namespace rlx::reward_detail
