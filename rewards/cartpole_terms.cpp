// The cart-pole reward of 001 Section 3.2.2: position part (3.2), orientation part (3.3)
// with the target angle of (3.4), and their product (3.5). Defaults are Table 3.3.
#include <cmath>
#include <memory>
#include <string>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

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

struct PositionParams {
  std::string x = "x";
  std::string xd = "xd";
  double scale_x = 1.3;  // 001 Table 3.3
};
struct AngleParams {
  std::string theta = "theta";
  std::string od = "od";
  double scale_theta = M_PI;  // 001 Table 3.3
};
// Both parts' options, under the same names.
struct CombinedParams : PositionParams, AngleParams {};

// Options shared by the three terms, for any P that has the part's members.
template <class P>
void add_position_options(Schema<P>& s) {
  s.expression("x", &P::x, "cart position [m]");
  s.expression("xd", &P::xd, "target cart position [m] (a goal)");
  s.number("scale_x", &P::scale_x, "m", "s_x (001 Table 3.3)", kPositive);
}
template <class P>
void add_angle_options(Schema<P>& s) {
  s.expression("theta", &P::theta, "pendulum angle [rad], 0 = upright");
  s.expression("od", &P::od,
               "target orientation (a goal): -1 swing down (theta_d = pi), +1 swing up "
               "(theta_d = 0); only the sign is used");
  s.number("scale_theta", &P::scale_theta, "rad", "s_theta (001 Table 3.3)", kPositive);
}

Schema<PositionParams> rx_schema() {
  Schema<PositionParams> s(reward_owner("cartpole_rx"));
  add_position_options(s);
  return s;
}
Schema<AngleParams> rtheta_schema() {
  Schema<AngleParams> s(reward_owner("cartpole_rtheta"));
  add_angle_options(s);
  return s;
}
Schema<CombinedParams> combined_schema() {
  Schema<CombinedParams> s(reward_owner("cartpole_combined"));
  add_position_options(s);
  add_angle_options(s);
  return s;
}

PositionPart position_part(const PositionParams& p, VarTable& vars, const std::string& key) {
  return {compile_formula(p.x, vars, key, "x"), compile_formula(p.xd, vars, key, "xd"),
          1.0 / p.scale_x};
}
AnglePart angle_part(const AngleParams& p, VarTable& vars, const std::string& key) {
  return {compile_formula(p.theta, vars, key, "theta"), compile_formula(p.od, vars, key, "od"),
          1.0 / p.scale_theta};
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

std::unique_ptr<RewardTerm> make_rx(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                    const std::string& key) {
  return std::make_unique<RxTerm>(position_part(rx_schema().read(cfg.values, key), vars, key));
}
std::unique_ptr<RewardTerm> make_rtheta(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                        const std::string& key) {
  return std::make_unique<RthetaTerm>(angle_part(rtheta_schema().read(cfg.values, key), vars, key));
}
std::unique_ptr<RewardTerm> make_combined(const RewardConfig& cfg, const RewardSpec&,
                                          VarTable& vars, const std::string& key) {
  const CombinedParams p = combined_schema().read(cfg.values, key);
  auto rx = position_part(p, vars, key);
  return std::make_unique<CombinedTerm>(std::move(rx), angle_part(p, vars, key));
}

}  // namespace

RewardSpec cartpole_rx_spec() {
  return {.name = "cartpole_rx",
          .summary = "cart-pole position reward",
          .formula = "r_x = (1 - |x - xd| / s_x)^2",
          .seed = "001 eq. (3.2), Table 3.3",
          .params = rx_schema().describe(),
          .make = &make_rx,
          .resolve = &resolve_with<PositionParams, rx_schema>};
}

RewardSpec cartpole_rtheta_spec() {
  return {.name = "cartpole_rtheta",
          .summary = "cart-pole orientation reward towards upright or hanging",
          .formula =
              "r_theta = (1 - |wrap(theta - theta_d)| / s_theta)^2, theta_d = pi if od < 0 else 0",
          .seed = "001 eqs. (3.3), (3.4), Table 3.3",
          .params = rtheta_schema().describe(),
          .make = &make_rtheta,
          .resolve = &resolve_with<AngleParams, rtheta_schema>};
}

RewardSpec cartpole_combined_spec() {
  return {.name = "cartpole_combined",
          .summary = "cart-pole position and orientation reward (product)",
          .formula = "r = r_x * r_theta",
          .seed = "001 eq. (3.5) with (3.2)-(3.4), Table 3.3",
          .params = combined_schema().describe(),
          .make = &make_combined,
          .resolve = &resolve_with<CombinedParams, combined_schema>};
}

}  // namespace rlx::reward_detail
