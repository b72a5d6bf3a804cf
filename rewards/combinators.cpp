// Combinators: a weighted sum and a scaled product of child terms.
#include <cmath>
#include <memory>
#include <vector>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

using Children = std::vector<std::unique_ptr<RewardTerm>>;

Children build_children(const RewardConfig& cfg, const RewardSpec& spec, VarTable& vars,
                        const std::string& key) {
  if (cfg.terms.empty())
    throw ConfigError(key + ".terms", "reward '" + spec.name + "' needs at least one term");
  Children out;
  out.reserve(cfg.terms.size());
  for (std::size_t i = 0; i < cfg.terms.size(); ++i)
    out.push_back(build_reward(cfg.terms[i], vars, key + ".terms[" + std::to_string(i) + "]"));
  return out;
}

// r = sum_i w_i r_i.
class SumTerm final : public RewardTerm {
 public:
  SumTerm(Children children, std::vector<double> weights)
      : children_(std::move(children)), weights_(std::move(weights)) {}
  double evaluate() const override {
    double r = 0.0;
    for (std::size_t i = 0; i < children_.size(); ++i) r += weights_[i] * children_[i]->evaluate();
    return r;
  }

 private:
  Children children_;
  std::vector<double> weights_;
};

// r = scale * prod_i r_i.
class ProductTerm final : public RewardTerm {
 public:
  ProductTerm(Children children, double scale) : children_(std::move(children)), scale_(scale) {}
  double evaluate() const override {
    double r = scale_;
    for (const auto& c : children_) r *= c->evaluate();
    return r;
  }

 private:
  Children children_;
  double scale_;
};

std::unique_ptr<RewardTerm> make_sum(const RewardConfig& cfg, const RewardSpec& spec,
                                     VarTable& vars, const std::string& key) {
  const Params p(cfg, spec, key);
  std::vector<double> weights = cfg.weights;
  if (weights.empty()) weights.assign(cfg.terms.size(), 1.0);
  if (weights.size() != cfg.terms.size())
    throw ConfigError(key + ".weights", "reward 'sum' has " + std::to_string(cfg.terms.size()) +
                                            " terms but " + std::to_string(weights.size()) +
                                            " weights; give one weight per term (or none)");
  for (std::size_t i = 0; i < weights.size(); ++i)
    if (!std::isfinite(weights[i]))
      throw ConfigError(key + ".weights[" + std::to_string(i) + "]", "weight is not finite");
  return std::make_unique<SumTerm>(build_children(cfg, spec, vars, key), std::move(weights));
}

std::unique_ptr<RewardTerm> make_product(const RewardConfig& cfg, const RewardSpec& spec,
                                         VarTable& vars, const std::string& key) {
  const Params p(cfg, spec, key);
  if (!cfg.weights.empty())
    throw ConfigError(key + ".weights",
                      "reward 'product' takes no weights (a weight would only scale the whole "
                      "product); use its 'scale' parameter, or a sum");
  const double scale = p.number("scale");
  return std::make_unique<ProductTerm>(build_children(cfg, spec, vars, key), scale);
}

}  // namespace

RewardSpec sum_spec() {
  return {"sum",
          "weighted sum of the child terms (`terms:`, optional `weights:`, one per term)",
          "r = sum_i w_i r_i (w_i = 1 when no weights are given)",
          "001 eq. (4.7) (crane: rc + rd + ro + rt + rl); any linear combination",
          {},
          true,
          &make_sum};
}

RewardSpec product_spec() {
  return {"product",
          "product of the child terms (`terms:`), times a constant",
          "r = scale * prod_i r_i",
          "001 eq. (3.5) (r = r_x r_theta)",
          {{"scale", RewardParam::Kind::number, "1", "constant factor of the product"}},
          true,
          &make_product};
}

}  // namespace rlx::reward_detail
