#pragma once
// A discrete twin of Gymnasium's Pendulum-v1 (semi-implicit Euler map with clips).
// State [theta, omega], theta = 0 upright and NOT wrapped, as Gymnasium keeps it.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

class PendulumGym final : public Plant {
 public:
  static const PlantInfo& static_info();
  // params in static_info().params order: g, m, l, max_speed, max_torque.
  static std::unique_ptr<Plant> make(const std::vector<double>& params);

  explicit PendulumGym(const std::vector<double>& params);
  const PlantInfo& info() const override { return info_; }
  // Throws std::logic_error: this plant is defined only by its discrete map.
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  void discrete_step(const double* x, const double* u, double dt, double* x_next) const override;
  std::vector<double> param_values() const override { return params_; }

 private:
  std::vector<double> params_;
  PlantInfo info_;
  double g_ = 0.0, m_ = 0.0, l_ = 0.0, max_speed_ = 0.0, max_torque_ = 0.0;
};

}  // namespace rlx
