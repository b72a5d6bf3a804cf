#include "plants/cartpole.hpp"

#include <cmath>
#include <stdexcept>

#include "plants/plant_params.hpp"

namespace rlx {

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
    i.params = {
        {"m", "kg", "pendulum mass", 0.3553, 1e-6, 1e3},
        {"a", "m", "hinge to pendulum centre of mass", 0.42, 1e-6, 1e2},
        {"J", "kg m^2", "pendulum inertia about its centre of mass", 0.03614, 0.0, 1e3},
        {"d", "N m s", "hinge friction coefficient", 0.005, 0.0, 1e3},
        {"g", "m/s^2", "gravitational acceleration", 9.81, 0.0, 1e2},
        {"u_max", "m/s^2", "cart acceleration limit (input bound)", 10.0, 1e-6, 1e4},
    };
    // The thesis steps 20 ms with an adaptive RK45; dp45 is the same method.
    i.default_integrator = "dp45";
    i.default_substeps = 1;
    i.default_dt = 0.02;
    return i;
  }();
  return info;
}

std::unique_ptr<Plant> CartPole::make(const std::vector<double>& params) {
  return std::make_unique<CartPole>(params);
}

CartPole::CartPole(const std::vector<double>& params)
    : params_(params), info_(info_with_values(static_info(), params)) {
  check_params(static_info(), params);
  const double m = params[0], a = params[1], J = params[2], g = params[4];
  gma_ = g * m * a;
  d_ = params[3];
  ma_ = m * a;
  inertia_ = a * a * m + J;
  u_max_ = params[5];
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
