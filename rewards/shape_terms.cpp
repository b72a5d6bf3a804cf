// Generic reward shapes of an error formula e: the eight r_x shapes of 001 Figure 3.5 are
// these three terms with different parameters.
#include <cmath>
#include <memory>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

using Kind = RewardParam::Kind;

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

std::unique_ptr<RewardTerm> make_exponential(const RewardConfig& cfg, const RewardSpec& spec,
                                             VarTable& vars, const std::string& key) {
  const Params p(cfg, spec, key);
  const double scale = p.positive("scale");
  const bool quadratic = p.choice("argument", {"linear", "quadratic"}) == "quadratic";
  const double offset = p.number("offset");
  return std::make_unique<ExponentialTerm>(p.formula("error", vars), scale, quadratic, offset);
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

std::unique_ptr<RewardTerm> make_linear_decay(const RewardConfig& cfg, const RewardSpec& spec,
                                              VarTable& vars, const std::string& key) {
  const Params p(cfg, spec, key);
  const double scale = p.positive("scale");
  const double power = p.positive("power");
  const bool clip = p.flag("clip_at_zero");
  if (!clip && power != std::floor(power))
    throw p.error("power",
                  "must be a whole number when clip_at_zero is 0 (1 - |e|/s can be "
                  "negative), got '" +
                      p.text("power") + "'");
  return std::make_unique<LinearDecayTerm>(p.formula("error", vars), scale, power, clip);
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

std::unique_ptr<RewardTerm> make_sparse(const RewardConfig& cfg, const RewardSpec& spec,
                                        VarTable& vars, const std::string& key) {
  const Params p(cfg, spec, key);
  Formula e = p.formula("error", vars);
  const double threshold = p.non_negative("threshold");
  const double inside = p.number("inside");
  const double outside = p.number("outside");
  return std::make_unique<SparseTerm>(std::move(e), threshold, inside, outside);
}

}  // namespace

RewardSpec exponential_spec() {
  return {"exponential",
          "exponential of an error; with offset > 0 it stays above zero far from the target",
          "r = (1 - offset) * exp(-|e|/s) [linear] or (1 - offset) * exp(-(e/s)^2) [quadratic], "
          "+ offset",
          "001 eq. (3.6) (linear, s = 1, offset 0) and Figure 3.5 (linear/quadratic, scaled with "
          "the 0.1 offset)",
          {{"error", Kind::expression, "", "error formula e, e.g. \"x - xd\""},
           {"scale", Kind::number, "1", "scale s of the error, in e's unit (> 0)"},
           {"argument", Kind::text, "linear", "linear: exp(-|e|/s); quadratic: exp(-(e/s)^2)"},
           {"offset", Kind::number, "0",
            "floor of the reward: r = (1 - offset) exp(.) + offset, so r(0) = 1 and r -> offset "
            "far away (Figure 3.5's offset variants: 0.1)"}},
          false,
          &make_exponential};
}

RewardSpec linear_decay_spec() {
  return {"linear_decay",
          "linear decay of an error, optionally raised to a power",
          "r = max(0, 1 - |e|/s)^power (without the max when clip_at_zero = 0)",
          "001 eqs. (3.2), (3.3) (power 2), (3.7) (power 1) and Figure 3.5",
          {{"error", Kind::expression, "", "error formula e, e.g. \"x - xd\""},
           {"scale", Kind::number, "1",
            "scale s: the error at which r reaches 0, in e's unit (> 0; 001 Table 3.3: "
            "s_x = 1.3 m, s_theta = pi rad)"},
           {"power", Kind::number, "1", "exponent (> 0; whole when clip_at_zero = 0)"},
           {"clip_at_zero", Kind::number, "1",
            "1: r = 0 for |e| > s; 0: the literal (1 - |e|/s)^power, which rises again past s "
            "for even powers"}},
          false,
          &make_linear_decay};
}

RewardSpec sparse_spec() {
  return {"sparse",
          "threshold reward: one value inside a band around the target, another outside",
          "r = inside if |e| <= threshold else outside",
          "001 Figure 3.5 (the two sparse shapes; their thresholds are not stated)",
          {{"error", Kind::expression, "", "error formula e, e.g. \"x - xd\""},
           {"threshold", Kind::number, "0.05",
            "half-width of the rewarded band, in e's unit (>= 0; our default, 5 cm for the "
            "cart position)"},
           {"inside", Kind::number, "1", "reward when |e| <= threshold"},
           {"outside", Kind::number, "0", "reward otherwise"}},
          false,
          &make_sparse};
}

}  // namespace rlx::reward_detail
