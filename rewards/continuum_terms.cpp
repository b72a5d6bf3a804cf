// The four continuum-robot rewards of 003 eqs. (6)-(9), on the tip-to-goal distance d of
// eq. (5). r2 and r4 compare d with its value before the step, d_prev, computed by the same
// formula over the prev_ values (see rename_to_prev).
#include <cmath>
#include <memory>
#include <string>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

// 003 eq. (5): the tip-to-goal distance.
const char* const kDistance = "sqrt((x - x_goal)^2 + (y - y_goal)^2)";

// Options every term shares (a P with a `d`, and for r2/r4 an `eps`).
template <class P>
void add_distance(Schema<P>& s) {
  s.expression("d", &P::d,
               "distance formula d [m] (003 eq. (5)); its previous-step value comes from the same "
               "formula with each state or defined variable replaced by its prev_ value");
}
template <class P>
void add_eps(Schema<P>& s) {
  s.number("eps", &P::eps, "m",
           "|d - d_prev| <= eps counts as 'unchanged' (>= 0; exact equality in 003)", 0.0);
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

struct R1Params {
  std::string d = kDistance;
};
struct R2Params {
  std::string d = kDistance;
  double eps = 1e-12;
};
struct R3Params {
  std::string d = kDistance;
  double weight = 0.7;  // 003 eq. (8)
};
struct R4Params {
  std::string d = kDistance;
  double eps = 1e-12;
  double band_200 = 0.025;
  double band_150 = 0.05;
  double band_100 = 0.1;
  int stall_in_bands = 1;
};

Schema<R1Params> r1_schema() {
  Schema<R1Params> s(reward_owner("continuum_r1"));
  add_distance(s);
  return s;
}
Schema<R2Params> r2_schema() {
  Schema<R2Params> s(reward_owner("continuum_r2"));
  add_distance(s);
  add_eps(s);
  return s;
}
Schema<R3Params> r3_schema() {
  Schema<R3Params> s(reward_owner("continuum_r3"));
  add_distance(s);
  s.number("weight", &R3Params::weight, "", "weight of the distance (003: 0.7)");
  return s;
}
Schema<R4Params> r4_schema() {
  using P = R4Params;
  Schema<P> s(reward_owner("continuum_r4"));
  add_distance(s);
  add_eps(s);
  s.number("band_200", &P::band_200, "m", "distance within which r4 = 200", 0.0);
  s.number("band_150", &P::band_150, "m", "distance within which r4 = 150 (>= band_200)", 0.0);
  s.number("band_100", &P::band_100, "m", "distance within which r4 = 100 (>= band_150)", 0.0);
  s.integer("stall_in_bands", &P::stall_in_bands,
            "1: the -100 for an unchanged d applies at every distance (checked first; 003 "
            "states it without restriction); 0: only beyond band_100, where 100 (d_prev - d) "
            "would be 0",
            0, 1);
  return s;
}

std::unique_ptr<RewardTerm> make_r1(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                    const std::string& key) {
  const R1Params p = r1_schema().read(cfg.values, key);
  return std::make_unique<R1Term>(compile_formula(p.d, vars, key, "d"));
}

std::unique_ptr<RewardTerm> make_r2(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                    const std::string& key) {
  const R2Params p = r2_schema().read(cfg.values, key);
  Formula d = compile_formula(p.d, vars, key, "d");
  Formula d_prev = compile_prev_formula(p.d, vars, key, "d");
  return std::make_unique<R2Term>(std::move(d), std::move(d_prev), p.eps);
}

std::unique_ptr<RewardTerm> make_r3(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                    const std::string& key) {
  const R3Params p = r3_schema().read(cfg.values, key);
  return std::make_unique<R3Term>(compile_formula(p.d, vars, key, "d"), p.weight);
}

std::unique_ptr<RewardTerm> make_r4(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                    const std::string& key) {
  const R4Params p = r4_schema().read(cfg.values, key);
  Formula d = compile_formula(p.d, vars, key, "d");
  Formula d_prev = compile_prev_formula(p.d, vars, key, "d");
  if (p.band_150 < p.band_200)
    throw param_error(key, "band_150", "must be >= band_200 (" + format_number(p.band_200) + ")");
  if (p.band_100 < p.band_150)
    throw param_error(key, "band_100", "must be >= band_150 (" + format_number(p.band_150) + ")");
  const R4Settings settings{p.band_200, p.band_150, p.band_100, p.eps, p.stall_in_bands == 1};
  return std::make_unique<R4Term>(std::move(d), std::move(d_prev), settings);
}

}  // namespace

RewardSpec continuum_r1_spec() {
  return {.name = "continuum_r1",
          .summary = "negative squared distance to the goal",
          .formula = "r1 = -d^2",
          .seed = "003 eq. (6)",
          .params = r1_schema().describe(),
          .make = &make_r1,
          .resolve = &resolve_with<R1Params, r1_schema>};
}

RewardSpec continuum_r2_spec() {
  return {.name = "continuum_r2",
          .summary = "sign of the distance change: +1 closer, -0.5 unchanged, -1 farther",
          .formula = "r2 = +1 if d < d_prev; -0.5 if |d - d_prev| <= eps; -1 if d > d_prev",
          .seed = "003 eq. (7)",
          .params = r2_schema().describe(),
          .make = &make_r2,
          .resolve = &resolve_with<R2Params, r2_schema>};
}

RewardSpec continuum_r3_spec() {
  return {.name = "continuum_r3",
          .summary = "negative weighted distance to the goal",
          .formula = "r3 = -weight * d",
          .seed = "003 eq. (8)",
          .params = r3_schema().describe(),
          .make = &make_r3,
          .resolve = &resolve_with<R3Params, r3_schema>};
}

RewardSpec continuum_r4_spec() {
  return {.name = "continuum_r4",
          .summary =
              "banded bonus near the goal, progress reward elsewhere, penalty for standing still",
          .formula =
              "r4 = -100 if |d - d_prev| <= eps; else 200 if d <= band_200, 150 if d <= "
              "band_150, 100 if d <= band_100, else 100 (d_prev - d)",
          .seed = "003 eq. (9)",
          .params = r4_schema().describe(),
          .make = &make_r4,
          .resolve = &resolve_with<R4Params, r4_schema>};
}

}  // namespace rlx::reward_detail
