// The forestry-crane grasp reward of 001 section 4.3.3: r = r_c + r_d + r_o + r_t + r_l (4.7),
// one term each, defaults from Table 4.6 (policy A). Every term reads its variables through
// formulas (defaults: the crane plant's outputs and the scenario's `delta`), so the relative
// pose of (4.5) is defined once, in the scenario.
#include <cmath>
#include <memory>
#include <string>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

struct RcParams {
  double value = 0.1;  // 001 section 4.3.3
};
struct RdParams {
  std::string delta = "delta";
  double w_d = 1.0, s_d = 4.0;  // Table 4.6
};
struct RoParams {
  std::string delta = "delta", q8 = "q8";
  double w_o = 1.0, s_o = 3.0, epsilon = 0.5;  // Table 4.6
};
struct RtParams {
  std::string delta = "delta", t1 = "t1", t2 = "t2", t3 = "t3";
  double w_t = 1.0, s_t = 0.0, epsilon = 0.5;  // Table 4.6, policy A (B: s_t = 0.5)
};
struct RlParams {
  std::string l_z = "l_z", l_z0 = "l_z0";
  std::string speed = "sqrt(u1^2 + u2^2 + u3^2 + u4^2 + u7^2 + u8^2)";
  double w_l = 10.0, s_l = 0.1;  // Table 4.6, policy A (B: w_l = 5)
};

template <class P>
void add_delta(Schema<P>& s) {
  s.expression("delta", &P::delta,
               "|delta|, the norm of the relative pose (4.5) [m, rad mixed as the thesis does]");
}

Schema<RcParams> rc_schema() {
  Schema<RcParams> s(reward_owner("crane_rc"));
  s.number("value", &RcParams::value, "-", "r_c, the constant exploration reward");
  return s;
}
Schema<RdParams> rd_schema() {
  Schema<RdParams> s(reward_owner("crane_rd"));
  add_delta(s);
  s.number("w_d", &RdParams::w_d, "-", "w_d (Table 4.6)", 0.0);
  s.number("s_d", &RdParams::s_d, "-", "s_d (Table 4.6)", kPositive);
  return s;
}
Schema<RoParams> ro_schema() {
  Schema<RoParams> s(reward_owner("crane_ro"));
  add_delta(s);
  s.expression("q8", &RoParams::q8, "grapple jaw coordinate (0 open, 3 closed)");
  s.number("w_o", &RoParams::w_o, "-", "w_o (Table 4.6)", 0.0);
  s.number("s_o", &RoParams::s_o, "rad", "s_o (Table 4.6)", kPositive);
  s.number("epsilon", &RoParams::epsilon, "-", "epsilon: |delta| below it counts as close", 0.0);
  return s;
}
Schema<RtParams> rt_schema() {
  Schema<RtParams> s(reward_owner("crane_rt"));
  add_delta(s);
  s.expression("t1", &RtParams::t1, "jaw 1 touches the log (1/0)");
  s.expression("t2", &RtParams::t2, "jaw 2 touches the log (1/0)");
  s.expression("t3", &RtParams::t3, "the upper plate touches the log (1/0)");
  s.number("w_t", &RtParams::w_t, "-", "w_t (Table 4.6)", 0.0);
  s.number("s_t", &RtParams::s_t, "-", "s_t: weight of the upper-plate contact (A 0, B 0.5)", 0.0);
  s.number("epsilon", &RtParams::epsilon, "-", "epsilon (Table 4.6)", 0.0);
  return s;
}
Schema<RlParams> rl_schema() {
  Schema<RlParams> s(reward_owner("crane_rl"));
  s.expression("l_z", &RlParams::l_z, "log height [m]");
  s.expression("l_z0", &RlParams::l_z0, "the log's rest height [m]");
  s.expression("speed", &RlParams::speed, "|u|, the norm of the speed set points");
  s.number("w_l", &RlParams::w_l, "-", "w_l (Table 4.6: A 10, B 5)", 0.0);
  s.number("s_l", &RlParams::s_l, "m", "s_l: lift that counts (Table 4.6)", kPositive);
  return s;
}

class RcTerm final : public RewardTerm {
 public:
  explicit RcTerm(double v) : v_(v) {}
  double evaluate() const override { return v_; }

 private:
  double v_;
};

// (4.8): r_d = w_d exp(-s_d |delta|).
class RdTerm final : public RewardTerm {
 public:
  RdTerm(Formula delta, const RdParams& p) : delta_(std::move(delta)), w_(p.w_d), s_(p.s_d) {}
  double evaluate() const override { return w_ * std::exp(-s_ * std::fabs(delta_.eval())); }

 private:
  Formula delta_;
  double w_, s_;
};

// (4.9): r_o = w_o (1 + q8 / s_o) if |delta| < epsilon, else w_o (1 - q8 / s_o): open while
// approaching (q8 = 0 open), close when near.
class RoTerm final : public RewardTerm {
 public:
  RoTerm(Formula delta, Formula q8, const RoParams& p)
      : delta_(std::move(delta)), q8_(std::move(q8)), p_(p) {}
  double evaluate() const override {
    const double q = q8_.eval() / p_.s_o;
    return p_.w_o * (std::fabs(delta_.eval()) < p_.epsilon ? 1.0 + q : 1.0 - q);
  }

 private:
  Formula delta_, q8_;
  RoParams p_;
};

// (4.10): r_t = w_t (t1 + t2 + s_t t3) if |delta| < epsilon, else 0.
class RtTerm final : public RewardTerm {
 public:
  RtTerm(Formula delta, Formula t1, Formula t2, Formula t3, const RtParams& p)
      : delta_(std::move(delta)),
        t1_(std::move(t1)),
        t2_(std::move(t2)),
        t3_(std::move(t3)),
        p_(p) {}
  double evaluate() const override {
    if (!(std::fabs(delta_.eval()) < p_.epsilon)) return 0.0;
    return p_.w_t * (t1_.eval() + t2_.eval() + p_.s_t * t3_.eval());
  }

 private:
  Formula delta_, t1_, t2_, t3_;
  RtParams p_;
};

// (4.11): r_l = w_l exp(-|u|) if l_z > l_z0 + s_l, else 0.
class RlTerm final : public RewardTerm {
 public:
  RlTerm(Formula lz, Formula lz0, Formula speed, const RlParams& p)
      : lz_(std::move(lz)), lz0_(std::move(lz0)), speed_(std::move(speed)), p_(p) {}
  double evaluate() const override {
    if (!(lz_.eval() > lz0_.eval() + p_.s_l)) return 0.0;
    return p_.w_l * std::exp(-std::fabs(speed_.eval()));
  }

 private:
  Formula lz_, lz0_, speed_;
  RlParams p_;
};

std::unique_ptr<RewardTerm> make_rc(const RewardConfig& cfg, const RewardSpec&, VarTable&,
                                    const std::string& key) {
  return std::make_unique<RcTerm>(rc_schema().read(cfg.values, key).value);
}
std::unique_ptr<RewardTerm> make_rd(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                    const std::string& key) {
  const RdParams p = rd_schema().read(cfg.values, key);
  return std::make_unique<RdTerm>(compile_formula(p.delta, vars, key, "delta"), p);
}
std::unique_ptr<RewardTerm> make_ro(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                    const std::string& key) {
  const RoParams p = ro_schema().read(cfg.values, key);
  return std::make_unique<RoTerm>(compile_formula(p.delta, vars, key, "delta"),
                                  compile_formula(p.q8, vars, key, "q8"), p);
}
std::unique_ptr<RewardTerm> make_rt(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                    const std::string& key) {
  const RtParams p = rt_schema().read(cfg.values, key);
  return std::make_unique<RtTerm>(
      compile_formula(p.delta, vars, key, "delta"), compile_formula(p.t1, vars, key, "t1"),
      compile_formula(p.t2, vars, key, "t2"), compile_formula(p.t3, vars, key, "t3"), p);
}
std::unique_ptr<RewardTerm> make_rl(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                    const std::string& key) {
  const RlParams p = rl_schema().read(cfg.values, key);
  return std::make_unique<RlTerm>(compile_formula(p.l_z, vars, key, "l_z"),
                                  compile_formula(p.l_z0, vars, key, "l_z0"),
                                  compile_formula(p.speed, vars, key, "speed"), p);
}

}  // namespace

RewardSpec crane_rc_spec() {
  return {.name = "crane_rc",
          .summary = "crane: constant exploration reward",
          .formula = "r_c = value",
          .seed = "001 section 4.3.3 (r_c = 0.1)",
          .params = rc_schema().describe(),
          .make = &make_rc,
          .resolve = &resolve_with<RcParams, rc_schema>};
}
RewardSpec crane_rd_spec() {
  return {.name = "crane_rd",
          .summary = "crane: approach the log (relative pose)",
          .formula = "r_d = w_d exp(-s_d |delta|)",
          .seed = "001 eq. (4.8), Table 4.6",
          .params = rd_schema().describe(),
          .make = &make_rd,
          .resolve = &resolve_with<RdParams, rd_schema>};
}
RewardSpec crane_ro_spec() {
  return {.name = "crane_ro",
          .summary = "crane: open the grapple far from the log, close it near",
          .formula = "r_o = w_o (1 + q8/s_o) if |delta| < epsilon else w_o (1 - q8/s_o)",
          .seed = "001 eq. (4.9), Table 4.6",
          .params = ro_schema().describe(),
          .make = &make_ro,
          .resolve = &resolve_with<RoParams, ro_schema>};
}
RewardSpec crane_rt_spec() {
  return {.name = "crane_rt",
          .summary = "crane: contacts of jaw 1, jaw 2 and the upper plate with the log",
          .formula = "r_t = w_t (t1 + t2 + s_t t3) if |delta| < epsilon else 0",
          .seed = "001 eq. (4.10), Table 4.6",
          .params = rt_schema().describe(),
          .make = &make_rt,
          .resolve = &resolve_with<RtParams, rt_schema>};
}
RewardSpec crane_rl_spec() {
  return {.name = "crane_rl",
          .summary = "crane: the log lifted, with still set points",
          .formula = "r_l = w_l exp(-|u|) if l_z > l_z0 + s_l else 0",
          .seed = "001 eq. (4.11), Table 4.6",
          .params = rl_schema().describe(),
          .make = &make_rl,
          .resolve = &resolve_with<RlParams, rl_schema>};
}

}  // namespace rlx::reward_detail
