// The unicycle (MEUR) rewards of 002 Section 3.3 on normalised states. The thesis states
// neither the weights nor the normalisation ranges: the defaults below are our choice
// (each state divided by a range of the size it reaches in a recovering episode, and the
// velocity penalty weighted down so the angle terms dominate). See docs/rewards.md.
#include <cmath>
#include <memory>

#include "rewards/term_support.hpp"
#include "rewards/terms.hpp"

namespace rlx::reward_detail {
namespace {

using Kind = RewardParam::Kind;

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

std::unique_ptr<RewardTerm> make_longitudinal(const RewardConfig& cfg, const RewardSpec& spec,
                                              VarTable& vars, const std::string& key) {
  const Params p(cfg, spec, key);
  const double inv_range[4] = {1.0 / p.positive("range_theta_p"),
                               1.0 / p.positive("range_dtheta_p"), 1.0 / p.positive("range_phi_dw"),
                               1.0 / p.positive("range_dphi_dw")};
  const double w[3] = {p.number("w_pa"), p.number("w_pv"), p.number("w_d")};
  // One by one, so that of several bad formulas the first in the spec is reported.
  Formula theta = p.formula("theta_p", vars);
  Formula dtheta = p.formula("dtheta_p", vars);
  Formula phi = p.formula("phi_dw", vars);
  Formula dphi = p.formula("dphi_dw", vars);
  Formula target = p.formula("phi_dp", vars);
  return std::make_unique<LongitudinalTerm>(std::move(theta), std::move(dtheta), std::move(phi),
                                            std::move(dphi), std::move(target), inv_range, w);
}

std::unique_ptr<RewardTerm> make_lateral(const RewardConfig& cfg, const RewardSpec& spec,
                                         VarTable& vars, const std::string& key) {
  const Params p(cfg, spec, key);
  const double inv_range[3] = {1.0 / p.positive("range_theta_r"),
                               1.0 / p.positive("range_dtheta_r"),
                               1.0 / p.positive("range_dphi_rw")};
  const double w[2] = {p.number("w_ra"), p.number("w_rv")};
  Formula theta = p.formula("theta_r", vars);
  Formula dtheta = p.formula("dtheta_r", vars);
  Formula dphi = p.formula("dphi_rw", vars);
  return std::make_unique<LateralTerm>(std::move(theta), std::move(dtheta), std::move(dphi),
                                       inv_range, w);
}

}  // namespace

RewardSpec meur_longitudinal_spec() {
  return {"meur_longitudinal",
          "unicycle pitch balance and drive-wheel positioning, on normalised states",
          "R = w_pa P_pa + w_pv P_pv + w_d R_d; P_pa = -|theta_p/a|, "
          "P_pv = -((dtheta_p/b)^2 + (dphi_dw/d)^2), R_d = 1 - |phi_dp - phi_dw|/c",
          "002 eq. (3.20) (weights and normalisation ranges not stated: our defaults)",
          {{"theta_p", Kind::expression, "theta_p", "pitch angle [rad]"},
           {"dtheta_p", Kind::expression, "dtheta_p", "pitch rate [rad/s]"},
           {"phi_dw", Kind::expression, "phi_dw", "drive-wheel angle [rad]"},
           {"dphi_dw", Kind::expression, "dphi_dw", "drive-wheel speed [rad/s]"},
           {"phi_dp", Kind::expression, "0",
            "destination drive-wheel angle phi_dp [rad]; default 0, the set point of 002's "
            "results (name a goal variable to move it)"},
           {"range_theta_p", Kind::number, "0.5", "normalisation a of theta_p [rad] (> 0)"},
           {"range_dtheta_p", Kind::number, "5", "normalisation b of dtheta_p [rad/s] (> 0)"},
           {"range_phi_dw", Kind::number, "50", "normalisation c of phi_dw and phi_dp [rad] (> 0)"},
           {"range_dphi_dw", Kind::number, "50", "normalisation d of dphi_dw [rad/s] (> 0)"},
           {"w_pa", Kind::number, "1", "weight of the pitch angle penalty"},
           {"w_pv", Kind::number, "0.1", "weight of the velocity penalty"},
           {"w_d", Kind::number, "1", "weight of the distance reward"}},
          false,
          &make_longitudinal};
}

RewardSpec meur_lateral_spec() {
  return {
      "meur_lateral",
      "unicycle roll balance with little reaction-wheel motion, on normalised states",
      "R = w_ra P_ra + w_rv P_rv; P_ra = -|theta_r/a|, P_rv = -((dtheta_r/b)^2 + (dphi_rw/d)^2)",
      "002 eq. (3.21) (weights and normalisation ranges not stated: our defaults)",
      {{"theta_r", Kind::expression, "theta_r", "roll angle [rad]"},
       {"dtheta_r", Kind::expression, "dtheta_r", "roll rate [rad/s]"},
       {"dphi_rw", Kind::expression, "dphi_rw", "reaction-wheel speed [rad/s]"},
       {"range_theta_r", Kind::number, "0.5", "normalisation a of theta_r [rad] (> 0)"},
       {"range_dtheta_r", Kind::number, "5", "normalisation b of dtheta_r [rad/s] (> 0)"},
       {"range_dphi_rw", Kind::number, "50", "normalisation d of dphi_rw [rad/s] (> 0)"},
       {"w_ra", Kind::number, "1", "weight of the roll angle penalty"},
       {"w_rv", Kind::number, "0.1", "weight of the velocity penalty"}},
      false,
      &make_lateral};
}

}  // namespace rlx::reward_detail
