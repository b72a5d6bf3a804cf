// The unicycle (MEUR) rewards of 002 Section 3.3 on normalised states. The thesis states
// neither the weights nor the normalisation ranges: the defaults below are our choice
// (each state divided by a range of the size it reaches in a recovering episode, the wheel
// angle by twice the test offset, and the velocity penalty weighted down so the angle terms
// dominate). See docs/rewards.md.
#include <cmath>
#include <memory>
#include <string>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

// (3.20): R = w_pa P_pa + w_pv P_pv + w_d R_d with P_pa = -|theta_p|,
// P_pv = -(dtheta_p^2 + dphi_dw^2), R_d = 1 - |phi_dp - phi_dw|, all on normalised values.
class LongitudinalTerm final : public RewardTerm {
 public:
  LongitudinalTerm(Formula theta, Formula dtheta, Formula phi, Formula dphi, Formula target,
                   const double inv_range[4], const double w[3])
      : theta_(std::move(theta)),
        dtheta_(std::move(dtheta)),
        phi_(std::move(phi)),
        dphi_(std::move(dphi)),
        target_(std::move(target)),
        inv_theta_(inv_range[0]),
        inv_dtheta_(inv_range[1]),
        inv_phi_(inv_range[2]),
        inv_dphi_(inv_range[3]),
        w_pa_(w[0]),
        w_pv_(w[1]),
        w_d_(w[2]) {}
  double evaluate() const override {
    const double theta_n = theta_.eval() * inv_theta_;
    const double dtheta_n = dtheta_.eval() * inv_dtheta_;
    const double dphi_n = dphi_.eval() * inv_dphi_;
    const double p_pa = -std::fabs(theta_n);
    const double p_pv = -(dtheta_n * dtheta_n + dphi_n * dphi_n);
    // |phi_dp_n - phi_dw_n| = |phi_dp - phi_dw| / range: both share the wheel-angle range.
    const double r_d = 1.0 - std::fabs(target_.eval() - phi_.eval()) * inv_phi_;
    return w_pa_ * p_pa + w_pv_ * p_pv + w_d_ * r_d;
  }

 private:
  Formula theta_, dtheta_, phi_, dphi_, target_;
  double inv_theta_, inv_dtheta_, inv_phi_, inv_dphi_;
  double w_pa_, w_pv_, w_d_;
};

// (3.21): R = w_ra P_ra + w_rv P_rv with P_ra = -|theta_r|, P_rv = -(dtheta_r^2 + dphi_rw^2).
class LateralTerm final : public RewardTerm {
 public:
  LateralTerm(Formula theta, Formula dtheta, Formula dphi, const double inv_range[3],
              const double w[2])
      : theta_(std::move(theta)),
        dtheta_(std::move(dtheta)),
        dphi_(std::move(dphi)),
        inv_theta_(inv_range[0]),
        inv_dtheta_(inv_range[1]),
        inv_dphi_(inv_range[2]),
        w_ra_(w[0]),
        w_rv_(w[1]) {}
  double evaluate() const override {
    const double theta_n = theta_.eval() * inv_theta_;
    const double dtheta_n = dtheta_.eval() * inv_dtheta_;
    const double dphi_n = dphi_.eval() * inv_dphi_;
    return -w_ra_ * std::fabs(theta_n) - w_rv_ * (dtheta_n * dtheta_n + dphi_n * dphi_n);
  }

 private:
  Formula theta_, dtheta_, dphi_;
  double inv_theta_, inv_dtheta_, inv_dphi_;
  double w_ra_, w_rv_;
};

struct LongitudinalParams {
  std::string theta_p = "theta_p";
  std::string dtheta_p = "dtheta_p";
  std::string phi_dw = "phi_dw";
  std::string dphi_dw = "dphi_dw";
  std::string phi_dp = "0";
  double range_theta_p = 0.5;
  double range_dtheta_p = 5.0;
  // c = 10 rad: twice the thesis's 5 rad test offset, so a run that balances but stays at the
  // start scores about half of one that returns (R_d 0.5 against 1); with 50 rad the distance
  // term barely registered (0.9 against 1). Beyond 10 rad R_d < 0: drifting away twice the
  // start distance costs more than falling.
  double range_phi_dw = 10.0;
  double range_dphi_dw = 50.0;
  double w_pa = 1.0;
  double w_pv = 0.1;
  double w_d = 1.0;
};

Schema<LongitudinalParams> longitudinal_schema() {
  using P = LongitudinalParams;
  Schema<P> s(reward_owner("meur_longitudinal"));
  s.expression("theta_p", &P::theta_p, "pitch angle [rad]");
  s.expression("dtheta_p", &P::dtheta_p, "pitch rate [rad/s]");
  s.expression("phi_dw", &P::phi_dw, "drive-wheel angle [rad]");
  s.expression("dphi_dw", &P::dphi_dw, "drive-wheel speed [rad/s]");
  s.expression("phi_dp", &P::phi_dp,
               "destination drive-wheel angle phi_dp [rad]; default 0, the set point of 002's "
               "results (name a goal variable to move it)");
  s.number("range_theta_p", &P::range_theta_p, "rad", "normalisation a of theta_p (> 0)",
           kPositive);
  s.number("range_dtheta_p", &P::range_dtheta_p, "rad/s", "normalisation b of dtheta_p (> 0)",
           kPositive);
  s.number("range_phi_dw", &P::range_phi_dw, "rad",
           "normalisation c of phi_dw and phi_dp (> 0); ours: twice the 5 rad offset of 002's "
           "test start, so that staying there earns R_d = 0.5 and returning 1",
           kPositive);
  s.number("range_dphi_dw", &P::range_dphi_dw, "rad/s", "normalisation d of dphi_dw (> 0)",
           kPositive);
  s.number("w_pa", &P::w_pa, "", "weight of the pitch angle penalty");
  s.number("w_pv", &P::w_pv, "", "weight of the velocity penalty");
  s.number("w_d", &P::w_d, "", "weight of the distance reward");
  return s;
}

struct LateralParams {
  std::string theta_r = "theta_r";
  std::string dtheta_r = "dtheta_r";
  std::string dphi_rw = "dphi_rw";
  double range_theta_r = 0.5;
  double range_dtheta_r = 5.0;
  double range_dphi_rw = 50.0;
  double w_ra = 1.0;
  double w_rv = 0.1;
};

Schema<LateralParams> lateral_schema() {
  using P = LateralParams;
  Schema<P> s(reward_owner("meur_lateral"));
  s.expression("theta_r", &P::theta_r, "roll angle [rad]");
  s.expression("dtheta_r", &P::dtheta_r, "roll rate [rad/s]");
  s.expression("dphi_rw", &P::dphi_rw, "reaction-wheel speed [rad/s]");
  s.number("range_theta_r", &P::range_theta_r, "rad", "normalisation a of theta_r (> 0)",
           kPositive);
  s.number("range_dtheta_r", &P::range_dtheta_r, "rad/s", "normalisation b of dtheta_r (> 0)",
           kPositive);
  s.number("range_dphi_rw", &P::range_dphi_rw, "rad/s", "normalisation d of dphi_rw (> 0)",
           kPositive);
  s.number("w_ra", &P::w_ra, "", "weight of the roll angle penalty");
  s.number("w_rv", &P::w_rv, "", "weight of the velocity penalty");
  return s;
}

std::unique_ptr<RewardTerm> make_longitudinal(const RewardConfig& cfg, const RewardSpec&,
                                              VarTable& vars, const std::string& key) {
  const LongitudinalParams p = longitudinal_schema().read(cfg.values, key);
  const double inv_range[4] = {1.0 / p.range_theta_p, 1.0 / p.range_dtheta_p, 1.0 / p.range_phi_dw,
                               1.0 / p.range_dphi_dw};
  const double w[3] = {p.w_pa, p.w_pv, p.w_d};
  // One by one, so that of several bad formulas the first in the spec is reported.
  Formula theta = compile_formula(p.theta_p, vars, key, "theta_p");
  Formula dtheta = compile_formula(p.dtheta_p, vars, key, "dtheta_p");
  Formula phi = compile_formula(p.phi_dw, vars, key, "phi_dw");
  Formula dphi = compile_formula(p.dphi_dw, vars, key, "dphi_dw");
  Formula target = compile_formula(p.phi_dp, vars, key, "phi_dp");
  return std::make_unique<LongitudinalTerm>(std::move(theta), std::move(dtheta), std::move(phi),
                                            std::move(dphi), std::move(target), inv_range, w);
}

std::unique_ptr<RewardTerm> make_lateral(const RewardConfig& cfg, const RewardSpec&, VarTable& vars,
                                         const std::string& key) {
  const LateralParams p = lateral_schema().read(cfg.values, key);
  const double inv_range[3] = {1.0 / p.range_theta_r, 1.0 / p.range_dtheta_r,
                               1.0 / p.range_dphi_rw};
  const double w[2] = {p.w_ra, p.w_rv};
  Formula theta = compile_formula(p.theta_r, vars, key, "theta_r");
  Formula dtheta = compile_formula(p.dtheta_r, vars, key, "dtheta_r");
  Formula dphi = compile_formula(p.dphi_rw, vars, key, "dphi_rw");
  return std::make_unique<LateralTerm>(std::move(theta), std::move(dtheta), std::move(dphi),
                                       inv_range, w);
}

}  // namespace

RewardSpec meur_longitudinal_spec() {
  return {.name = "meur_longitudinal",
          .summary = "unicycle pitch balance and drive-wheel positioning, on normalised states",
          .formula =
              "R = w_pa P_pa + w_pv P_pv + w_d R_d; P_pa = -|theta_p/a|, "
              "P_pv = -((dtheta_p/b)^2 + (dphi_dw/d)^2), R_d = 1 - |phi_dp - phi_dw|/c",
          .seed = "002 eq. (3.20) (weights and normalisation ranges not stated: our defaults)",
          .params = longitudinal_schema().describe(),
          .make = &make_longitudinal,
          .resolve = &resolve_with<LongitudinalParams, longitudinal_schema>};
}

RewardSpec meur_lateral_spec() {
  return {
      .name = "meur_lateral",
      .summary = "unicycle roll balance with little reaction-wheel motion, on normalised states",
      .formula =
          "R = w_ra P_ra + w_rv P_rv; P_ra = -|theta_r/a|, "
          "P_rv = -((dtheta_r/b)^2 + (dphi_rw/d)^2)",
      .seed = "002 eq. (3.21) (weights and normalisation ranges not stated: our defaults)",
      .params = lateral_schema().describe(),
      .make = &make_lateral,
      .resolve = &resolve_with<LateralParams, lateral_schema>};
}

}  // namespace rlx::reward_detail
