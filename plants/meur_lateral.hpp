#pragma once
// MEUR unicycle, lateral (roll) axis: a reaction-wheel pendulum, 002 eqs. (2.9)-(2.14).
// State [theta_r, dtheta_r, phi_rw, dphi_rw]; theta_r = 0 upright.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

class MeurLateral final : public Plant {
 public:
  static const PlantInfo& static_info();
  // params in static_info().params order: m1, m2, J1, J2, L1, L2, g, tau_max, linear.
  static std::unique_ptr<Plant> make(const std::vector<double>& params);

  explicit MeurLateral(const std::vector<double>& params);
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  std::vector<double> param_values() const override { return params_; }

 private:
  std::vector<double> params_;
  PlantInfo info_;
  double inv_M_ = 0.0;   // 1 / (m1 L1^2 + J1 + m2 L2^2)
  double c_ = 0.0;       // (m1 L1 + m2 L2) g
  double inv_J2_ = 0.0;  // 1 / J2
  double tau_max_ = 0.0;
  bool linear_ = false;
};

}  // namespace rlx
