// The four continuum-robot rewards of 003 eqs. (6)-(9), on the tip-to-goal distance d of
// eq. (5). r2 and r4 compare d with its value before the step, d_prev, computed by the same
// formula over the prev_ values (see rename_to_prev).
#include <cmath>
#include <memory>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

using Kind = RewardParam::Kind;

RewardParam distance_param() {
  return {"d", Kind::expression, "sqrt((x - x_goal)^2 + (y - y_goal)^2)",
          "distance formula d [m] (003 eq. (5)); its previous-step value comes from the same "
          "formula with each state or defined variable replaced by its prev_ value"};
}
RewardParam eps_param() {
  return {"eps", Kind::number, "1e-12",
          "|d - d_prev| <= eps counts as 'unchanged' [m] (>= 0; exact equality in 003)"};
}

// (6): r1 = -d^2. (The extracted text lost the minus sign; 003's prose fixes it.)
class R1Term final : public RewardTerm {
 public:
  explicit R1Term(Formula d) : d_(std::move(d)) {}
  double evaluate() const override {
    const double d = d_.eval();
    return -d * d;
  }

 private:
  Formula d_;
};

// (7): r2 = +1 if d < d_prev, -0.5 if d = d_prev, -1 if d > d_prev.
class R2Term final : public RewardTerm {
 public:
  R2Term(Formula d, Formula d_prev, double eps)
      : d_(std::move(d)), d_prev_(std::move(d_prev)), eps_(eps) {}
  double evaluate() const override {
    const double change = d_.eval() - d_prev_.eval();
    if (std::fabs(change) <= eps_) return -0.5;
    return change < 0.0 ? 1.0 : -1.0;
  }

 private:
  Formula d_, d_prev_;
  double eps_;
};

// (8): r3 = -0.7 d.
class R3Term final : public RewardTerm {
 public:
  R3Term(Formula d, double weight) : d_(std::move(d)), weight_(weight) {}
  double evaluate() const override { return -weight_ * d_.eval(); }

 private:
  Formula d_;
  double weight_;
};

// (9): 200 / 150 / 100 within the three bands, else 100 (d_prev - d); -100 when d is unchanged.
struct R4Settings {
  double band_200, band_150, band_100, eps;
  bool stall_in_bands;
};
class R4Term final : public RewardTerm {
 public:
  R4Term(Formula d, Formula d_prev, R4Settings s)
      : d_(std::move(d)), d_prev_(std::move(d_prev)), s_(s) {}
  double evaluate() const override {
    const double d = d_.eval();
    const double progress = d_prev_.eval() - d;
    const bool unchanged = std::fabs(progress) <= s_.eps;
    if (unchanged && s_.stall_in_bands) return -100.0;
    if (d <= s_.band_200) return 200.0;
    if (d <= s_.band_150) return 150.0;
    if (d <= s_.band_100) return 100.0;
    if (unchanged) return -100.0;
    return 100.0 * progress;
  }

 private:
  Formula d_, d_prev_;
  R4Settings s_;
};

std::unique_ptr<RewardTerm> make_r1(const RewardConfig& cfg, const RewardSpec& spec, VarTable& vars,
                                    const std::string& key) {
  const Params p(cfg, spec, key);
  return std::make_unique<R1Term>(p.formula("d", vars));
}

std::unique_ptr<RewardTerm> make_r2(const RewardConfig& cfg, const RewardSpec& spec, VarTable& vars,
                                    const std::string& key) {
  const Params p(cfg, spec, key);
  Formula d = p.formula("d", vars);
  Formula d_prev = p.prev_formula("d", vars);
  return std::make_unique<R2Term>(std::move(d), std::move(d_prev), p.non_negative("eps"));
}

std::unique_ptr<RewardTerm> make_r3(const RewardConfig& cfg, const RewardSpec& spec, VarTable& vars,
                                    const std::string& key) {
  const Params p(cfg, spec, key);
  Formula d = p.formula("d", vars);
  return std::make_unique<R3Term>(std::move(d), p.number("weight"));
}

std::unique_ptr<RewardTerm> make_r4(const RewardConfig& cfg, const RewardSpec& spec, VarTable& vars,
                                    const std::string& key) {
  const Params p(cfg, spec, key);
  Formula d = p.formula("d", vars);
  Formula d_prev = p.prev_formula("d", vars);
  R4Settings s{p.non_negative("band_200"), p.non_negative("band_150"), p.non_negative("band_100"),
               p.non_negative("eps"), p.flag("stall_in_bands")};
  if (s.band_150 < s.band_200)
    throw p.error("band_150", "must be >= band_200 (" + p.text("band_200") + ")");
  if (s.band_100 < s.band_150)
    throw p.error("band_100", "must be >= band_150 (" + p.text("band_150") + ")");
  return std::make_unique<R4Term>(std::move(d), std::move(d_prev), s);
}

}  // namespace

RewardSpec continuum_r1_spec() {
  return {"continuum_r1",
          "negative squared distance to the goal",
          "r1 = -d^2",
          "003 eq. (6)",
          {distance_param()},
          false,
          &make_r1};
}

RewardSpec continuum_r2_spec() {
  return {"continuum_r2",
          "sign of the distance change: +1 closer, -0.5 unchanged, -1 farther",
          "r2 = +1 if d < d_prev; -0.5 if |d - d_prev| <= eps; -1 if d > d_prev",
          "003 eq. (7)",
          {distance_param(), eps_param()},
          false,
          &make_r2};
}

RewardSpec continuum_r3_spec() {
  return {"continuum_r3",
          "negative weighted distance to the goal",
          "r3 = -weight * d",
          "003 eq. (8)",
          {distance_param(), {"weight", Kind::number, "0.7", "weight of the distance (003: 0.7)"}},
          false,
          &make_r3};
}

RewardSpec continuum_r4_spec() {
  return {"continuum_r4",
          "banded bonus near the goal, progress reward elsewhere, penalty for standing still",
          "r4 = -100 if |d - d_prev| <= eps; else 200 if d <= band_200, 150 if d <= band_150, "
          "100 if d <= band_100, else 100 (d_prev - d)",
          "003 eq. (9)",
          {distance_param(),
           eps_param(),
           {"band_200", Kind::number, "0.025", "distance [m] within which r4 = 200"},
           {"band_150", Kind::number, "0.05", "distance [m] within which r4 = 150"},
           {"band_100", Kind::number, "0.1", "distance [m] within which r4 = 100"},
           {"stall_in_bands", Kind::number, "1",
            "1: the -100 for an unchanged d applies at every distance (checked first; 003 "
            "states it without restriction); 0: only beyond band_100, where 100 (d_prev - d) "
            "would be 0"}},
          false,
          &make_r4};
}

}  // namespace rlx::reward_detail
