#include "plants/meur/meur_longitudinal.hpp"

#include <cmath>

#include "plants/meur/meur_axis.hpp"

namespace rlx {

const Schema<MeurLongitudinalParams>& MeurLongitudinal::schema() {
  using P = MeurLongitudinalParams;
  static const Schema<P> s =
      Schema<P>("plant meur_longitudinal")
          .number("m3", &P::m3, "kg", "drive-wheel mass (Table 2.1 m3)", 0.0, 1e3)
          .number("m4", &P::m4, "kg", "mass of body + reaction wheel, m1 + m2 (not in Table 2.1)",
                  0.0, 1e3)
          .number("J3", &P::J3, "kg m^2", "drive-wheel inertia", 0.0, 1e3)
          .number("J4", &P::J4, "kg m^2", "longitudinal frame inertia", 0.0, 1e3)
          .number("L4", &P::L4, "m", "height of the centre of mass (with reaction wheel)", 0.0, 1e2)
          .number("r", &P::r, "m", "drive-wheel radius", 1e-6, 1e2)
          .number("g", &P::g, "m/s^2", "gravitational acceleration", 0.0, 1e2)
          .number("tau_max", &P::tau_max, "N m", "motor torque limit (input bound)", 1e-6, 1e4)
          .boolean("linear", &P::linear, "true: linearised model (2.24); false: nonlinear (2.20)");
  return s;
}

const PlantInfo& MeurLongitudinal::static_info() {
  static const PlantInfo info = [] {
    PlantInfo i;
    i.name = "meur_longitudinal";
    i.summary = "MEUR unicycle pitch axis: inverted pendulum on the drive wheel (002 sec. 2.1.2)";
    i.equation = "002 eqs. (2.18)-(2.21) (nonlinear), (2.24) (linear, linear: true), Table 2.1";
    i.assumptions =
        "Decoupled from the roll axis, rigid bodies, no slip, no friction (002 sec. 2.1). The "
        "nonlinear model solves the 2x2 mass-matrix system (2.20) in closed form at every "
        "call (its determinant J_eq (m4 L4^2 + J4) - (m4 r L4 cos)^2 is > 0 for any "
        "parameters). (2.20) was re-derived from the Lagrangian (2.18)-(2.19) and agrees; "
        "(2.23) as printed has a typo in its third term and is not used. The linear model is "
        "(2.24) with J_eq,lon2 = (J_eq + m4 L4^2 + J4 + 2 m4 r L4) - (J_eq + m4 r L4)^2 / J_eq, "
        "which is the Schur complement of (2.20) at theta_p = 0 (tests check it equals the "
        "linearisation of (2.20)). Table 2.1 lacks m4: m4 = m1 + m2 = 7.0 kg (docs/sources.md), "
        "consistent with (m1 L1 + m2 L2)/m4 = 0.209 m ~ L4. m3 is the drive-wheel mass "
        "(Table 2.1 labels it 'frame mass', but (2.18) puts it at the wheel radius). theta_p is "
        "absolute, phi_dw is the wheel angle relative to the body. tau_lon is clipped to "
        "[-tau_max, tau_max]. The thesis integrates with RK4, 0.1 s.";
    describe_meur_axis(i, {"theta_p", "pitch", "phi_dw", "drive-wheel", "tau_lon", 1.25});
    i.params = schema().describe();
    return i;
  }();
  return info;
}

std::unique_ptr<Plant> MeurLongitudinal::make(const OptionValues& values) {
  return std::make_unique<MeurLongitudinal>(schema().read(values, "plant.params"));
}

MeurLongitudinal::MeurLongitudinal(const MeurLongitudinalParams& p) : p_(p), info_(static_info()) {
  const double m3 = p.m3, m4 = p.m4, J3 = p.J3, J4 = p.J4, L4 = p.L4, r = p.r, g = p.g;
  j_eq_ = m3 * r * r + m4 * r * r + J3;  // (2.21)
  j_body_ = m4 * L4 * L4 + J4;
  j_top_ = j_eq_ + j_body_;
  mrl_ = m4 * r * L4;
  mgl_ = m4 * g * L4;
  const double det0 = j_eq_ * j_body_ - mrl_ * mrl_;
  if (!(j_eq_ > 0.0) || !(det0 > 0.0))
    throw ConfigError("plant.params.r",
                      "plant meur_longitudinal: the mass matrix of (2.20) is singular for these "
                      "parameters");
  // (2.24): J_eq,lon2 = (J_eq + m4 L4^2 + J4 + 2 m4 r L4) - (J_eq + m4 r L4)^2 / J_eq.
  const double b0 = j_eq_ + mrl_;
  const double j_eq2 = (j_top_ + 2.0 * mrl_) - b0 * b0 / j_eq_;
  a_th_ = mgl_ / j_eq2;
  b_th_ = -b0 / (j_eq_ * j_eq2);
  a_ph_ = -b0 * mgl_ / (j_eq_ * j_eq2);
  b_ph_ = b0 * b0 / (j_eq_ * j_eq_ * j_eq2) + 1.0 / j_eq_;
  tau_max_ = p.tau_max;
  linear_ = p.linear;
  info_.inputs[0].lo = -tau_max_;
  info_.inputs[0].hi = tau_max_;
}

void MeurLongitudinal::rhs(double, const double* x, const double* u, double* dxdt) const {
  const double tau = clip(u[0], -tau_max_, tau_max_);
  const double th = x[0], dth = x[1];
  double th_dd = 0.0, ph_dd = 0.0;
  if (linear_) {
    th_dd = a_th_ * th + b_th_ * tau;
    ph_dd = a_ph_ * th + b_ph_ * tau;
  } else {
    // (2.20): [a b; b c] [phi'', theta''] = [f1, f2], solved by the 2x2 inverse.
    const double s = std::sin(th), c = std::cos(th);
    const double a = j_eq_;
    const double b = j_eq_ + mrl_ * c;
    const double cc = j_top_ + 2.0 * mrl_ * c;
    const double centripetal = mrl_ * dth * dth * s;
    const double f1 = tau + centripetal;
    const double f2 = centripetal + mgl_ * s;
    // a cc - b^2 expanded, which avoids the cancellation of the direct form.
    const double inv_det = 1.0 / (j_eq_ * j_body_ - mrl_ * mrl_ * c * c);
    ph_dd = (cc * f1 - b * f2) * inv_det;
    th_dd = (a * f2 - b * f1) * inv_det;
  }
  dxdt[0] = dth;
  dxdt[1] = th_dd;
  dxdt[2] = x[3];
  dxdt[3] = ph_dd;
}

}  // namespace rlx
