#pragma once
// Torque-limited pendulum swing-up, the Doya (2000) benchmark named in seed 000:
// m l^2 theta'' = -mu omega + m g l sin(theta) + u, theta = 0 upright.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

class Pendulum final : public Plant {
 public:
  static const PlantInfo& static_info();
  // params in static_info().params order: m, l, g, mu, u_max.
  static std::unique_ptr<Plant> make(const std::vector<double>& params);

  explicit Pendulum(const std::vector<double>& params);
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  std::vector<double> param_values() const override { return params_; }

 private:
  std::vector<double> params_;
  PlantInfo info_;
  double g_over_l_ = 0.0;  // g / l
  double inv_ml2_ = 0.0;   // 1 / (m l^2)
  double mu_ = 0.0;
  double u_max_ = 0.0;
};

}  // namespace rlx
