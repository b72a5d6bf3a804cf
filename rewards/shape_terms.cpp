// Generic reward shapes of an error formula e: the eight r_x shapes of 001 Figure 3.5 are
// these three terms with different parameters.
#include <cmath>
#include <memory>
#include <string>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

// r = (1 - offset) * exp(-k) + offset, k = |e|/s (linear) or (e/s)^2 (quadratic).
class ExponentialTerm final : public RewardTerm {
 public:
  ExponentialTerm(Formula e, double scale, bool quadratic, double offset)
      : e_(std::move(e)),
        inv_scale_(1.0 / scale),
        quadratic_(quadratic),
        gain_(1.0 - offset),
        offset_(offset) {}
  double evaluate() const override {
    const double a = e_.eval() * inv_scale_;
    const double k = quadratic_ ? a * a : std::fabs(a);
    return gain_ * std::exp(-k) + offset_;
  }

 private:
  Formula e_;
  double inv_scale_;
  bool quadratic_;
  double gain_, offset_;
};

enum class Argument { linear, quadratic };

struct ExponentialParams {
  std::string error;
  double scale = 1.0;
  Argument argument = Argument::linear;
  double offset = 0.0;
};

Schema<ExponentialParams> exponential_schema() {
  using P = ExponentialParams;
  Schema<P> s(reward_owner("exponential"));
  s.expression("error", &P::error, "error formula e, e.g. \"x - xd\"", true);
  s.number("scale", &P::scale, "", "scale s of the error, in e's unit (> 0)", kPositive);
  s.choice("argument", &P::argument,
           {{"linear", Argument::linear}, {"quadratic", Argument::quadratic}},
           "linear: exp(-|e|/s); quadratic: exp(-(e/s)^2)");
  s.number("offset", &P::offset, "",
           "floor of the reward: r = (1 - offset) exp(.) + offset, so r(0) = 1 and r -> offset "
           "far away (Figure 3.5's offset variants: 0.1)");
  return s;
}

std::unique_ptr<RewardTerm> make_exponential(const RewardConfig& cfg, const RewardSpec&,
                                             VarTable& vars, const std::string& key) {
  const ExponentialParams p = exponential_schema().read(cfg.values, key);
  return std::make_unique<ExponentialTerm>(compile_formula(p.error, vars, key, "error"), p.scale,
                                           p.argument == Argument::quadratic, p.offset);
}

// r = b^power with b = 1 - |e|/s, and b = max(0, b) when clip_at_zero.
class LinearDecayTerm final : public RewardTerm {
 public:
  LinearDecayTerm(Formula e, double scale, double power, bool clip)
      : e_(std::move(e)), inv_scale_(1.0 / scale), power_(power), clip_(clip) {
    // Small whole powers (the seed's 1 and 2) by multiplication: exact and cheaper than pow.
    if (power == std::floor(power) && power >= 1.0 && power <= 8.0)
      int_power_ = static_cast<int>(power);
  }
  double evaluate() const override {
    double b = 1.0 - std::fabs(e_.eval()) * inv_scale_;
    if (clip_ && b < 0.0) b = 0.0;
    if (int_power_ == 0) return std::pow(b, power_);
    double r = b;
    for (int i = 1; i < int_power_; ++i) r *= b;
    return r;
  }

 private:
  Formula e_;
  double inv_scale_, power_;
  bool clip_;
  int int_power_ = 0;  // 0 = use std::pow
};

struct LinearDecayParams {
  std::string error;
  double scale = 1.0;
  double power = 1.0;
  int clip_at_zero = 1;
};

Schema<LinearDecayParams> linear_decay_schema() {
  using P = LinearDecayParams;
  Schema<P> s(reward_owner("linear_decay"));
  s.expression("error", &P::error, "error formula e, e.g. \"x - xd\"", true);
  s.number("scale", &P::scale, "",
           "scale s: the error at which r reaches 0, in e's unit (> 0; 001 Table 3.3: "
           "s_x = 1.3 m, s_theta = pi rad)",
           kPositive);
  s.number("power", &P::power, "", "exponent (> 0; whole when clip_at_zero = 0)", kPositive);
  s.integer("clip_at_zero", &P::clip_at_zero,
            "1: r = 0 for |e| > s; 0: the literal (1 - |e|/s)^power, which rises again past s "
            "for even powers",
            0, 1);
  return s;
}

std::unique_ptr<RewardTerm> make_linear_decay(const RewardConfig& cfg, const RewardSpec&,
                                              VarTable& vars, const std::string& key) {
  const LinearDecayParams p = linear_decay_schema().read(cfg.values, key);
  const bool clip = p.clip_at_zero == 1;
  if (!clip && p.power != std::floor(p.power))
    throw param_error(key, "power",
                      "must be a whole number when clip_at_zero is 0 (1 - |e|/s can be "
                      "negative), got '" +
                          format_number(p.power) + "'");
  return std::make_unique<LinearDecayTerm>(compile_formula(p.error, vars, key, "error"), p.scale,
                                           p.power, clip);
}

class SparseTerm final : public RewardTerm {
 public:
  SparseTerm(Formula e, double threshold, double inside, double outside)
      : e_(std::move(e)), threshold_(threshold), inside_(inside), outside_(outside) {}
  double evaluate() const override {
    return std::fabs(e_.eval()) <= threshold_ ? inside_ : outside_;
  }

 private:
  Formula e_;
  double threshold_, inside_, outside_;
};

struct SparseParams {
  std::string error;
  double threshold = 0.05;
  double inside = 1.0;
  double outside = 0.0;
};

Schema<SparseParams> sparse_schema() {
  using P = SparseParams;
  Schema<P> s(reward_owner("sparse"));
  s.expression("error", &P::error, "error formula e, e.g. \"x - xd\"", true);
  s.number("threshold", &P::threshold, "",
           "half-width of the rewarded band, in e's unit (>= 0; our default, 5 cm for the "
           "cart position)",
           0.0);
  s.number("inside", &P::inside, "", "reward when |e| <= threshold");
  s.number("outside", &P::outside, "", "reward otherwise");
  return s;
}

std::unique_ptr<RewardTerm> make_sparse(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                        const std::string& key) {
  const SparseParams p = sparse_schema().read(cfg.values, key);
  return std::make_unique<SparseTerm>(compile_formula(p.error, vars, key, "error"), p.threshold,
                                      p.inside, p.outside);
}

}  // namespace

RewardSpec exponential_spec() {
  return {
      .name = "exponential",
      .summary = "exponential of an error; with offset > 0 it stays above zero far from the target",
      .formula =
          "r = (1 - offset) * exp(-|e|/s) [linear] or (1 - offset) * exp(-(e/s)^2) "
          "[quadratic], + offset",
      .seed =
          "001 eq. (3.6) (linear, s = 1, offset 0) and Figure 3.5 (linear/quadratic, "
          "scaled with the 0.1 offset)",
      .params = exponential_schema().describe(),
      .make = &make_exponential,
      .resolve = &resolve_with<ExponentialParams, exponential_schema>};
}

RewardSpec linear_decay_spec() {
  return {.name = "linear_decay",
          .summary = "linear decay of an error, optionally raised to a power",
          .formula = "r = max(0, 1 - |e|/s)^power (without the max when clip_at_zero = 0)",
          .seed = "001 eqs. (3.2), (3.3) (power 2), (3.7) (power 1) and Figure 3.5",
          .params = linear_decay_schema().describe(),
          .make = &make_linear_decay,
          .resolve = &resolve_with<LinearDecayParams, linear_decay_schema>};
}

RewardSpec sparse_spec() {
  return {.name = "sparse",
          .summary = "threshold reward: one value inside a band around the target, another outside",
          .formula = "r = inside if |e| <= threshold else outside",
          .seed = "001 Figure 3.5 (the two sparse shapes; their thresholds are not stated)",
          .params = sparse_schema().describe(),
          .make = &make_sparse,
          .resolve = &resolve_with<SparseParams, sparse_schema>};
}

}  // namespace rlx::reward_detail
