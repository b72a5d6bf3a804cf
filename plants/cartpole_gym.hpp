#pragma once
// A twin of Gymnasium's CartPole-v1 (Barto, Sutton & Anderson 1983, as gymnasium's
// cartpole.py writes it): the force on the cart is the input, state [x, x_dot, theta,
// theta_dot], theta = 0 upright. Integrated with rlx's `euler` (1 substep, dt = tau = 0.02),
// which is exactly Gymnasium's kinematics_integrator = "euler" update.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

class CartPoleGym final : public Plant {
 public:
  static const PlantInfo& static_info();
  // params in static_info().params order: gravity, masscart, masspole, length, force_mag.
  static std::unique_ptr<Plant> make(const std::vector<double>& params);

  explicit CartPoleGym(const std::vector<double>& params);
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  std::vector<double> param_values() const override { return params_; }

 private:
  std::vector<double> params_;
  PlantInfo info_;
  double gravity_ = 0.0, masspole_ = 0.0, total_mass_ = 0.0, length_ = 0.0;
  double polemass_length_ = 0.0, force_mag_ = 0.0;
};

}  // namespace rlx
