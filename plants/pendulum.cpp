#include "plants/pendulum.hpp"

#include <cmath>

namespace rlx {

const Schema<PendulumParams>& Pendulum::schema() {
  using P = PendulumParams;
  static const Schema<P> s =
      Schema<P>("plant pendulum")
          .number("m", &P::m, "kg", "mass", 1e-6, 1e3)
          .number("l", &P::l, "m", "length (hinge to mass)", 1e-6, 1e2)
          .number("g", &P::g, "m/s^2", "gravitational acceleration", 0.0, 1e2)
          .number("mu", &P::mu, "N m s", "viscous friction at the hinge", 0.0, 1e3)
          .number("u_max", &P::u_max, "N m", "torque limit (input bound)", 1e-6, 1e4);
  return s;
}

const PlantInfo& Pendulum::static_info() {
  static const PlantInfo info = [] {
    PlantInfo i;
    i.name = "pendulum";
    i.summary = "torque-limited pendulum swing-up (Doya 2000; seed 000)";
    i.equation = "000 (pendulum swing-up): m l^2 theta'' = -mu omega + m g l sin(theta) + u";
    i.assumptions =
        "Point mass m at distance l from a frictional hinge (viscous coefficient mu). theta = 0 "
        "is upright and is not wrapped (use wrap() in formulas); theta = pi hangs down. The "
        "torque u is clipped to [-u_max, u_max]; with u_max = 5 N m < m g l the pendulum "
        "cannot be lifted directly and must be swung up. With mu = 0 and u = 0, "
        "E = 0.5 m l^2 omega^2 + m g l cos(theta) is conserved. Defaults follow seed 000's "
        "Doya benchmark with g = 9.81 (Doya used 9.8).";
    i.states = {
        {"theta", "rad", "angle from upright (not wrapped)", -kInf, kInf},
        {"omega", "rad/s", "angular velocity", -kInf, kInf},
    };
    i.inputs = {{"u", "N m", "torque at the hinge", -5.0, 5.0}};
    i.params = schema().describe();
    // rk4 with one 20 ms step per control period: an unforced swing from near the top
    // (|omega| up to 6.2 rad/s, 0.12 rad per step) drifts in energy by 4.8e-7 of m g l over
    // 10 s (tests/test_energy.cpp), far below what learning notices, so substeps buy nothing;
    // the input only changes at control periods, so no substep is needed to resolve it.
    i.default_integrator = "rk4";
    i.default_substeps = 1;
    i.default_dt = 0.02;
    return i;
  }();
  return info;
}

std::unique_ptr<Plant> Pendulum::make(const OptionValues& values) {
  return std::make_unique<Pendulum>(schema().read(values, "plant.params"));
}

Pendulum::Pendulum(const PendulumParams& p) : p_(p), info_(static_info()) {
  g_over_l_ = p.g / p.l;
  inv_ml2_ = 1.0 / (p.m * p.l * p.l);
  mu_ = p.mu;
  u_max_ = p.u_max;
  info_.inputs[0].lo = -u_max_;
  info_.inputs[0].hi = u_max_;
}

void Pendulum::rhs(double, const double* x, const double* u, double* dxdt) const {
  const double torque = clip(u[0], -u_max_, u_max_);
  // theta'' = (-mu omega + m g l sin(theta) + u) / (m l^2)
  dxdt[0] = x[1];
  dxdt[1] = g_over_l_ * std::sin(x[0]) + inv_ml2_ * (torque - mu_ * x[1]);
}

}  // namespace rlx
