#pragma once
// A twin of Gymnasium's CartPole-v1 (Barto, Sutton & Anderson 1983, as gymnasium's
// cartpole.py writes it): the force on the cart is the input, state [x, x_dot, theta,
// theta_dot], theta = 0 upright. Integrated with rlx's `euler` (1 substep, dt = tau = 0.02),
// which is exactly Gymnasium's kinematics_integrator = "euler" update.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

// Gymnasium CartPole-v1's constants (the defaults).
struct CartPoleGymParams {
  double gravity = 9.8;     // [m/s^2]
  double masscart = 1.0;    // [kg]
  double masspole = 0.1;    // [kg]
  double length = 0.5;      // HALF the pole length [m]
  double force_mag = 10.0;  // [N]
};

class CartPoleGym final : public Plant {
 public:
  static const PlantInfo& static_info();
  static const Schema<CartPoleGymParams>& schema();
  static std::unique_ptr<Plant> make(const OptionValues& values);

  explicit CartPoleGym(const CartPoleGymParams& p = {});
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  OptionValues param_values() const override { return schema().write(p_); }

 private:
  CartPoleGymParams p_;
  PlantInfo info_;
  double gravity_ = 0.0, masspole_ = 0.0, total_mass_ = 0.0, length_ = 0.0;
  double polemass_length_ = 0.0, force_mag_ = 0.0;
};

}  // namespace rlx
