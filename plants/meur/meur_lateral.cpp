#include "plants/meur/meur_lateral.hpp"

#include <cmath>

#include "plants/meur/meur_axis.hpp"

namespace rlx {

const Schema<MeurLateralParams>& MeurLateral::schema() {
  using P = MeurLateralParams;
  static const Schema<P> s =
      Schema<P>("plant meur_lateral")
          .number("m1", &P::m1, "kg", "body mass at height L1 (Table 2.1 m1)", 0.0, 1e3)
          .number("m2", &P::m2, "kg", "reaction-wheel mass", 0.0, 1e3)
          .number("J1", &P::J1, "kg m^2", "lateral frame inertia", 0.0, 1e3)
          .number("J2", &P::J2, "kg m^2", "reaction-wheel inertia", 1e-9, 1e3)
          .number("L1", &P::L1, "m", "height of the centre of mass without the reaction wheel", 0.0,
                  1e2)
          .number("L2", &P::L2, "m", "reaction-wheel height", 0.0, 1e2)
          .number("g", &P::g, "m/s^2", "gravitational acceleration", 0.0, 1e2)
          .number("tau_max", &P::tau_max, "N m", "motor torque limit (input bound)", 1e-6, 1e4)
          .boolean("linear", &P::linear, "true: linearised model (2.14); false: nonlinear (2.9)");
  return s;
}

const PlantInfo& MeurLateral::static_info() {
  static const PlantInfo info = [] {
    PlantInfo i;
    i.name = "meur_lateral";
    i.summary = "MEUR unicycle roll axis: reaction-wheel pendulum (002 sec. 2.1.1)";
    i.equation = "002 eq. (2.9) (nonlinear), (2.14) (linear, linear: true), Table 2.1";
    i.assumptions =
        "Lateral and longitudinal dynamics decoupled, rigid bodies, no friction (002 sec. 2.1). "
        "Solving the mass matrix of (2.9) in closed form gives theta_r'' = (c sin(theta_r) - "
        "tau)/M and phi_rw'' = tau/J2 - theta_r'' with M = m1 L1^2 + J1 + m2 L2^2 and c = (m1 "
        "L1 + m2 L2) g; linear: true replaces sin(theta_r) by theta_r (2.14). theta_r is the "
        "absolute roll angle (0 upright), phi_rw the wheel angle relative to the body. m1 is "
        "the mass at height L1 (Table 2.1 labels m1 'drive wheel mass' and m3 'frame mass'; "
        "the equations use m1 as the body, we keep the values as the equations use them). "
        "tau_lat is clipped to [-tau_max, tau_max]. The thesis integrates with RK4, 0.1 s.";
    describe_meur_axis(i, {"theta_r", "roll", "phi_rw", "reaction-wheel", "tau_lat", 8.0});
    i.params = schema().describe();
    return i;
  }();
  return info;
}

std::unique_ptr<Plant> MeurLateral::make(const OptionValues& values) {
  return std::make_unique<MeurLateral>(schema().read(values, "plant.params"));
}

MeurLateral::MeurLateral(const MeurLateralParams& p) : p_(p), info_(static_info()) {
  const double M = p.m1 * p.L1 * p.L1 + p.J1 + p.m2 * p.L2 * p.L2;
  if (!(M > 0.0))
    throw ConfigError("plant.params.m1", "plant meur_lateral: m1 L1^2 + J1 + m2 L2^2 must be > 0");
  inv_M_ = 1.0 / M;
  c_ = (p.m1 * p.L1 + p.m2 * p.L2) * p.g;
  inv_J2_ = 1.0 / p.J2;
  tau_max_ = p.tau_max;
  linear_ = p.linear;
  info_.inputs[0].lo = -tau_max_;
  info_.inputs[0].hi = tau_max_;
}

void MeurLateral::rhs(double, const double* x, const double* u, double* dxdt) const {
  const double tau = clip(u[0], -tau_max_, tau_max_);
  const double theta = x[0];
  // (2.9) solved for the accelerations; (2.12)-(2.13) when linear.
  const double gravity = linear_ ? theta : std::sin(theta);
  const double theta_dd = (c_ * gravity - tau) * inv_M_;
  dxdt[0] = x[1];
  dxdt[1] = theta_dd;
  dxdt[2] = x[3];
  dxdt[3] = tau * inv_J2_ - theta_dd;  // (2.10)
}

}  // namespace rlx
