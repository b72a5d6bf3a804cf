#pragma once
// A discrete twin of Gymnasium's Pendulum-v1 (semi-implicit Euler map with clips).
// State [theta, omega], theta = 0 upright and NOT wrapped, as Gymnasium keeps it.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

// Gymnasium Pendulum-v1's constants (the defaults).
struct PendulumGymParams {
  double g = 10.0;          // [m/s^2]
  double m = 1.0;           // rod mass [kg]
  double l = 1.0;           // rod length [m]
  double max_speed = 8.0;   // angular velocity clip [rad/s]
  double max_torque = 2.0;  // torque clip [N m]
};

class PendulumGym final : public Plant {
 public:
  static const PlantInfo& static_info();
  static const Schema<PendulumGymParams>& schema();
  static std::unique_ptr<Plant> make(const OptionValues& values);

  explicit PendulumGym(const PendulumGymParams& p = {});
  const PlantInfo& info() const override { return info_; }
  // Throws std::logic_error: this plant is defined only by its discrete map.
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  void discrete_step(const double* x, const double* u, double dt, double* x_next) const override;
  OptionValues param_values() const override { return schema().write(p_); }

 private:
  PendulumGymParams p_;
  PlantInfo info_;
  double g_ = 0.0, m_ = 0.0, l_ = 0.0, max_speed_ = 0.0, max_torque_ = 0.0;
};

}  // namespace rlx
