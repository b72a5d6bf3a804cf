// The cart-pole reward of 001 Section 3.2.2: position part (3.2), orientation part (3.3)
// with the target angle of (3.4), and their product (3.5). Defaults are Table 3.3.
#include <cmath>
#include <memory>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

using Kind = RewardParam::Kind;

// (3.2): r_x = (1 - |x - xd| / s_x)^2. Not clipped, as written: with |x|, |xd| <= 0.65 m and
// s_x = 1.3 m the base stays in [0, 1].
struct PositionPart {
  Formula x, xd;
  double inv_scale;
  double operator()() const {
    const double b = 1.0 - std::fabs(x.eval() - xd.eval()) * inv_scale;
    return b * b;
  }
};

// (3.3), (3.4): r_theta = (1 - |wrap(theta - theta_d)| / s_theta)^2 with theta_d = pi for a
// swing-down target (od = -1) and 0 for swing-up (od = +1). The wrap is what the thesis gets
// from computing theta from its sine and cosine; with s_theta = pi the base is in [0, 1].
struct AnglePart {
  Formula theta, od;
  double inv_scale;
  double operator()() const {
    const double target = od.eval() < 0.0 ? M_PI : 0.0;
    const double b = 1.0 - std::fabs(wrap_pi(theta.eval() - target)) * inv_scale;
    return b * b;
  }
};

PositionPart position_part(const Params& p, VarTable& vars) {
  return {p.formula("x", vars), p.formula("xd", vars), 1.0 / p.positive("scale_x")};
}
AnglePart angle_part(const Params& p, VarTable& vars) {
  return {p.formula("theta", vars), p.formula("od", vars), 1.0 / p.positive("scale_theta")};
}

class RxTerm final : public RewardTerm {
 public:
  explicit RxTerm(PositionPart rx) : rx_(std::move(rx)) {}
  double evaluate() const override { return rx_(); }

 private:
  PositionPart rx_;
};

class RthetaTerm final : public RewardTerm {
 public:
  explicit RthetaTerm(AnglePart rt) : rt_(std::move(rt)) {}
  double evaluate() const override { return rt_(); }

 private:
  AnglePart rt_;
};

// (3.5): r = r_x * r_theta.
class CombinedTerm final : public RewardTerm {
 public:
  CombinedTerm(PositionPart rx, AnglePart rt) : rx_(std::move(rx)), rt_(std::move(rt)) {}
  double evaluate() const override { return rx_() * rt_(); }

 private:
  PositionPart rx_;
  AnglePart rt_;
};

std::unique_ptr<RewardTerm> make_rx(const RewardConfig& cfg, const RewardSpec& spec, VarTable& vars,
                                    const std::string& key) {
  const Params p(cfg, spec, key);
  return std::make_unique<RxTerm>(position_part(p, vars));
}
std::unique_ptr<RewardTerm> make_rtheta(const RewardConfig& cfg, const RewardSpec& spec,
                                        VarTable& vars, const std::string& key) {
  const Params p(cfg, spec, key);
  return std::make_unique<RthetaTerm>(angle_part(p, vars));
}
std::unique_ptr<RewardTerm> make_combined(const RewardConfig& cfg, const RewardSpec& spec,
                                          VarTable& vars, const std::string& key) {
  const Params p(cfg, spec, key);
  auto rx = position_part(p, vars);
  return std::make_unique<CombinedTerm>(std::move(rx), angle_part(p, vars));
}

// Parameter docs shared by the three terms (functions, not globals: no static-init order).
RewardParam x_param() { return {"x", Kind::expression, "x", "cart position [m]"}; }
RewardParam xd_param() {
  return {"xd", Kind::expression, "xd", "target cart position [m] (a goal)"};
}
RewardParam scale_x_param() { return {"scale_x", Kind::number, "1.3", "s_x [m] (001 Table 3.3)"}; }
RewardParam theta_param() {
  return {"theta", Kind::expression, "theta", "pendulum angle [rad], 0 = upright"};
}
RewardParam od_param() {
  return {"od", Kind::expression, "od",
          "target orientation (a goal): -1 swing down (theta_d = pi), +1 swing up "
          "(theta_d = 0); only the sign is used"};
}
RewardParam scale_theta_param() {
  return {"scale_theta", Kind::number, "pi", "s_theta [rad] (001 Table 3.3)"};
}

}  // namespace

RewardSpec cartpole_rx_spec() {
  return {"cartpole_rx",
          "cart-pole position reward",
          "r_x = (1 - |x - xd| / s_x)^2",
          "001 eq. (3.2), Table 3.3",
          {x_param(), xd_param(), scale_x_param()},
          false,
          &make_rx};
}

RewardSpec cartpole_rtheta_spec() {
  return {"cartpole_rtheta",
          "cart-pole orientation reward towards upright or hanging",
          "r_theta = (1 - |wrap(theta - theta_d)| / s_theta)^2, theta_d = pi if od < 0 else 0",
          "001 eqs. (3.3), (3.4), Table 3.3",
          {theta_param(), od_param(), scale_theta_param()},
          false,
          &make_rtheta};
}

RewardSpec cartpole_combined_spec() {
  return {"cartpole_combined",
          "cart-pole position and orientation reward (product)",
          "r = r_x * r_theta",
          "001 eq. (3.5) with (3.2)-(3.4), Table 3.3",
          {x_param(), xd_param(), scale_x_param(), theta_param(), od_param(), scale_theta_param()},
          false,
          &make_combined};
}

}  // namespace rlx::reward_detail
