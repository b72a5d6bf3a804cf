#include "plants/cartpole_gym.hpp"

#include <cmath>

namespace rlx {

const Schema<CartPoleGymParams>& CartPoleGym::schema() {
  using P = CartPoleGymParams;
  static const Schema<P> s =
      Schema<P>("plant cartpole_gym")
          .number("gravity", &P::gravity, "m/s^2", "gravitational acceleration", 0.0, 1e2)
          .number("masscart", &P::masscart, "kg", "cart mass", 1e-6, 1e3)
          .number("masspole", &P::masspole, "kg", "pole mass", 1e-6, 1e3)
          .number("length", &P::length, "m", "HALF the pole length (pivot to centre of mass)", 1e-6,
                  1e2)
          .number("force_mag", &P::force_mag, "N",
                  "force limit (input bound); Gymnasium's two actions are +-force_mag", 1e-6, 1e4);
  return s;
}

const PlantInfo& CartPoleGym::static_info() {
  static const PlantInfo info = [] {
    PlantInfo i;
    i.name = "cartpole_gym";
    i.summary = "Gymnasium CartPole-v1, step for step (force on the cart, Euler, tau 0.02)";
    i.equation =
        "Gymnasium CartPole-v1 step() (Barto, Sutton & Anderson 1983; Florian 2007): "
        "temp = (F + m_p l theta_dot^2 sin(theta)) / (m_c + m_p); "
        "theta_acc = (g sin(theta) - cos(theta) temp) / (l (4/3 - m_p cos(theta)^2 / "
        "(m_c + m_p))); x_acc = temp - m_p l theta_acc cos(theta) / (m_c + m_p)";
    i.assumptions =
        "l is HALF the pole length (Gymnasium's `length`), the pole a uniform rod; no "
        "friction. Gymnasium's default kinematics_integrator 'euler' updates x += tau x_dot, "
        "x_dot += tau x_acc, theta += tau theta_dot, theta_dot += tau theta_acc, all from the "
        "old state: that is explicit Euler of this ODE, so use integrator euler, 1 substep, "
        "dt = tau = 0.02 (the defaults) to reproduce it to rounding (rlx steps in double; "
        "Gymnasium returns float32 observations of a float64 state). Gymnasium's two actions "
        "are F = -force_mag and +force_mag: list them as env.actions [-10, 10]. Termination "
        "(|x| > 2.4 or |theta| > 12 deg), reward 1 per step and the 500-step limit belong "
        "to the scenario (scenarios/cartpole/gym.yaml). theta = 0 is upright, positive "
        "theta leans towards +x, and theta is not wrapped.";
    i.states = {
        {"x", "m", "cart position (Gymnasium terminates at |x| > 2.4)", -4.8, 4.8},
        {"x_dot", "m/s", "cart velocity", -kInf, kInf},
        {"theta", "rad", "pole angle from upright (terminates at |theta| > 12 deg)", -0.42, 0.42},
        {"theta_dot", "rad/s", "pole angular velocity", -kInf, kInf},
    };
    i.inputs = {{"force", "N", "horizontal force on the cart", -10.0, 10.0}};
    i.params = schema().describe();
    i.default_integrator = "euler";
    i.default_substeps = 1;
    i.default_dt = 0.02;  // Gymnasium's tau
    return i;
  }();
  return info;
}

std::unique_ptr<Plant> CartPoleGym::make(const OptionValues& values) {
  return std::make_unique<CartPoleGym>(schema().read(values, "plant.params"));
}

CartPoleGym::CartPoleGym(const CartPoleGymParams& p) : p_(p), info_(static_info()) {
  gravity_ = p.gravity;
  masspole_ = p.masspole;
  total_mass_ = p.masspole + p.masscart;  // Gymnasium: masspole + masscart
  length_ = p.length;
  polemass_length_ = p.masspole * p.length;
  force_mag_ = p.force_mag;
  info_.inputs[0].lo = -force_mag_;
  info_.inputs[0].hi = force_mag_;
}

void CartPoleGym::rhs(double, const double* x, const double* u, double* dxdt) const {
  const double force = clip(u[0], -force_mag_, force_mag_);
  const double theta_dot = x[3];
  const double costheta = std::cos(x[2]);
  const double sintheta = std::sin(x[2]);
  // Gymnasium's expressions in Gymnasium's operation order, so the Euler step matches it to
  // rounding: Python's v**2 is pow(v, 2), the correctly rounded v * v, and the products
  // associate left to right as there.
  const double theta_dot_sq = theta_dot * theta_dot;
  const double temp = (force + polemass_length_ * theta_dot_sq * sintheta) / total_mass_;
  const double thetaacc = (gravity_ * sintheta - costheta * temp) /
                          (length_ * (4.0 / 3.0 - masspole_ * (costheta * costheta) / total_mass_));
  const double xacc = temp - polemass_length_ * thetaacc * costheta / total_mass_;
  dxdt[0] = x[1];
  dxdt[1] = xacc;
  dxdt[2] = theta_dot;
  dxdt[3] = thetaacc;
}

}  // namespace rlx
