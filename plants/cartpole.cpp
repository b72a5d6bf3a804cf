#include "plants/cartpole.hpp"

#include <cmath>

namespace rlx {

const Schema<CartPoleParams>& CartPole::schema() {
  using P = CartPoleParams;
  static const Schema<P> s =
      Schema<P>("plant cartpole")
          .number("m", &P::m, "kg", "pendulum mass", 1e-6, 1e3)
          .number("a", &P::a, "m", "hinge to pendulum centre of mass", 1e-6, 1e2)
          .number("J", &P::J, "kg m^2", "pendulum inertia about its centre of mass", 0.0, 1e3)
          .number("d", &P::d, "N m s", "hinge friction coefficient", 0.0, 1e3)
          .number("g", &P::g, "m/s^2", "gravitational acceleration", 0.0, 1e2)
          .number("u_max", &P::u_max, "m/s^2", "cart acceleration limit (input bound)", 1e-6, 1e4);
  return s;
}

const PlantInfo& CartPole::static_info() {
  static const PlantInfo info = [] {
    PlantInfo i;
    i.name = "cartpole";
    i.summary = "inverted pendulum on a cart, cart acceleration as input (001 ch. 3)";
    i.equation = "001 eq. (3.1), Table 3.1";
    i.assumptions =
        "The cart is driven by its acceleration u (a cascaded PI loop makes the motor track "
        "it), so the cart's mass and the pendulum's reaction on it do not appear. theta = 0 "
        "is upright, theta is not wrapped (use wrap() in formulas). J is the pendulum's "
        "inertia about its centre of mass, so a^2 m + J is the inertia about the hinge. "
        "Friction acts only at the hinge (d omega). u is clipped to [-u_max, u_max]. With "
        "d = 0 and u = 0, E = 0.5 (J + m a^2) omega^2 + m g a cos(theta) is conserved. The "
        "track limit |x| <= 0.65 m is a termination rule of the scenario, not of the plant.";
    i.states = {
        {"x", "m", "cart position", -kInf, kInf},
        {"v", "m/s", "cart velocity", -kInf, kInf},
        {"theta", "rad", "pendulum angle from upright (not wrapped)", -kInf, kInf},
        {"omega", "rad/s", "pendulum angular velocity", -kInf, kInf},
    };
    i.inputs = {{"u", "m/s^2", "cart acceleration", -10.0, 10.0}};
    i.params = schema().describe();
    // The thesis steps 20 ms with an adaptive RK45; dp45 is the same method.
    i.default_integrator = "dp45";
    i.default_substeps = 1;
    i.default_dt = 0.02;
    return i;
  }();
  return info;
}

std::unique_ptr<Plant> CartPole::make(const OptionValues& values) {
  return std::make_unique<CartPole>(schema().read(values, "plant.params"));
}

CartPole::CartPole(const CartPoleParams& p) : p_(p), info_(static_info()) {
  gma_ = p.g * p.m * p.a;
  d_ = p.d;
  ma_ = p.m * p.a;
  inertia_ = p.a * p.a * p.m + p.J;
  u_max_ = p.u_max;
  info_.inputs[0].lo = -u_max_;
  info_.inputs[0].hi = u_max_;
}

void CartPole::rhs(double, const double* x, const double* u, double* dxdt) const {
  const double acc = clip(u[0], -u_max_, u_max_);
  const double theta = x[2], omega = x[3];
  // eq. (3.1): x' = v, v' = u, theta' = omega,
  // omega' = (g m a sin(theta) - d omega)/(a^2 m + J) + m a cos(theta)/(a^2 m + J) u.
  dxdt[0] = x[1];
  dxdt[1] = acc;
  dxdt[2] = omega;
  dxdt[3] = (gma_ * std::sin(theta) - d_ * omega + ma_ * std::cos(theta) * acc) / inertia_;
}

}  // namespace rlx
