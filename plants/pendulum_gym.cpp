#include "plants/pendulum_gym.hpp"

#include <cmath>
#include <stdexcept>

namespace rlx {

const Schema<PendulumGymParams>& PendulumGym::schema() {
  using P = PendulumGymParams;
  static const Schema<P> s =
      Schema<P>("plant pendulum_gym")
          .number("g", &P::g, "m/s^2", "gravitational acceleration (Gymnasium default g=10.0)", 0.0,
                  1e2)
          .number("m", &P::m, "kg", "rod mass", 1e-6, 1e3)
          .number("l", &P::l, "m", "rod length", 1e-6, 1e2)
          .number("max_speed", &P::max_speed, "rad/s", "angular velocity clip", 1e-6, 1e4)
          .number("max_torque", &P::max_torque, "N m", "torque clip (input bound)", 1e-6, 1e4);
  return s;
}

const PlantInfo& PendulumGym::static_info() {
  static const PlantInfo info = [] {
    PlantInfo i;
    i.name = "pendulum_gym";
    i.summary = "Gymnasium Pendulum-v1, step for step (discrete map)";
    i.equation =
        "Gymnasium Pendulum-v1 step(): u = clip(u, -max_torque, max_torque); "
        "omega' = clip(omega + (3 g / (2 l) sin(theta) + 3 / (m l^2) u) dt, -max_speed, "
        "max_speed); theta' = theta + omega' dt";
    i.assumptions =
        "A discrete map, not an ODE: use integrator 'discrete' (rhs() throws). Semi-implicit "
        "Euler as Gymnasium: the new velocity is clipped first, then moves the angle. The rod "
        "is uniform (inertia m l^2 / 3 about the hinge, hence the factors 3/2 and 3). theta = "
        "0 is upright and is NOT wrapped (Gymnasium stores the raw angle; its observation is "
        "[cos(theta), sin(theta), omega]). Gymnasium's reward, implemented in rewards/ and "
        "not here, is -(angle_normalize(theta)^2 + 0.1 omega^2 + 0.001 u^2) evaluated on the "
        "PRE-step state and the clipped torque; angle_normalize maps to [-pi, pi). Gymnasium "
        "resets theta ~ U(-pi, pi), omega ~ U(-1, 1) and truncates at 200 steps (scenario "
        "settings). rlx computes in double; Gymnasium returns float32 observations.";
    i.states = {
        {"theta", "rad", "angle from upright (not wrapped)", -kInf, kInf},
        {"omega", "rad/s", "angular velocity (clipped to +-max_speed by the map)", -8.0, 8.0},
    };
    i.inputs = {{"u", "N m", "torque", -2.0, 2.0}};
    i.params = schema().describe();
    i.default_integrator = "discrete";
    i.default_substeps = 1;
    i.default_dt = 0.05;  // Gymnasium's self.dt
    i.discrete = true;
    return i;
  }();
  return info;
}

std::unique_ptr<Plant> PendulumGym::make(const OptionValues& values) {
  return std::make_unique<PendulumGym>(schema().read(values, "plant.params"));
}

PendulumGym::PendulumGym(const PendulumGymParams& p) : p_(p), info_(static_info()) {
  g_ = p.g;
  m_ = p.m;
  l_ = p.l;
  max_speed_ = p.max_speed;
  max_torque_ = p.max_torque;
  info_.states[1].lo = -max_speed_;
  info_.states[1].hi = max_speed_;
  info_.inputs[0].lo = -max_torque_;
  info_.inputs[0].hi = max_torque_;
}

void PendulumGym::rhs(double, const double*, const double*, double*) const {
  throw std::logic_error(
      "plant 'pendulum_gym' is a discrete map (Gymnasium Pendulum-v1): use integrator "
      "'discrete', not an ODE method");
}

void PendulumGym::discrete_step(const double* x, const double* u, double dt, double* x_next) const {
  const double th = x[0], thdot = x[1];
  const double torque = clip(u[0], -max_torque_, max_torque_);
  // Same operation order as Gymnasium so that results match to rounding.
  double newthdot =
      thdot + (3.0 * g_ / (2.0 * l_) * std::sin(th) + 3.0 / (m_ * l_ * l_) * torque) * dt;
  newthdot = clip(newthdot, -max_speed_, max_speed_);
  x_next[0] = th + newthdot * dt;
  x_next[1] = newthdot;
}

}  // namespace rlx
