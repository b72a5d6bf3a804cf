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

// Their parameters; children (`terms:`) and `weights:` are read by the loader into
// RewardConfig::terms / weights, not through the schema.
struct SumParams {};
struct ProductParams {
  double scale = 1.0;
};

Schema<SumParams> sum_schema() { return Schema<SumParams>(reward_owner("sum")); }
Schema<ProductParams> product_schema() {
  Schema<ProductParams> s(reward_owner("product"));
  s.number("scale", &ProductParams::scale, "", "constant factor of the product");
  return s;
}

std::unique_ptr<RewardTerm> make_sum(const RewardConfig& cfg, const RewardSpec& spec,
                                     VarTable& vars, const std::string& key) {
  sum_schema().read(cfg.values, key);  // sum takes no parameters: rejects any written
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
  const ProductParams p = product_schema().read(cfg.values, key);
  if (!cfg.weights.empty())
    throw ConfigError(key + ".weights",
                      "reward 'product' takes no weights (a weight would only scale the whole "
                      "product); use its 'scale' parameter, or a sum");
  return std::make_unique<ProductTerm>(build_children(cfg, spec, vars, key), p.scale);
}

}  // namespace

RewardSpec sum_spec() {
  return {
      .name = "sum",
      .summary = "weighted sum of the child terms (`terms:`, optional `weights:`, one per term)",
      .formula = "r = sum_i w_i r_i (w_i = 1 when no weights are given)",
      .seed = "001 eq. (4.7) (crane: rc + rd + ro + rt + rl); any linear combination",
      .params = sum_schema().describe(),
      .combinator = true,
      .make = &make_sum,
      .resolve = &resolve_with<SumParams, sum_schema>};
}

RewardSpec product_spec() {
  return {.name = "product",
          .summary = "product of the child terms (`terms:`), times a constant",
          .formula = "r = scale * prod_i r_i",
          .seed = "001 eq. (3.5) (r = r_x r_theta)",
          .params = product_schema().describe(),
          .combinator = true,
          .make = &make_product,
          .resolve = &resolve_with<ProductParams, product_schema>};
}

}  // namespace rlx::reward_detail
