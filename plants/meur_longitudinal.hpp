#pragma once
// MEUR unicycle, longitudinal (pitch) axis: body on the drive wheel, 002 eqs. (2.18)-(2.24).
// State [theta_p, dtheta_p, phi_dw, dphi_dw]; theta_p = 0 upright.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

class MeurLongitudinal final : public Plant {
 public:
  static const PlantInfo& static_info();
  // params in static_info().params order: m3, m4, J3, J4, L4, r, g, tau_max, linear.
  static std::unique_ptr<Plant> make(const std::vector<double>& params);

  explicit MeurLongitudinal(const std::vector<double>& params);
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  std::vector<double> param_values() const override { return params_; }

 private:
  std::vector<double> params_;
  PlantInfo info_;
  double j_eq_ = 0.0;    // J_eq,lon = m3 r^2 + m4 r^2 + J3 (2.21)
  double j_body_ = 0.0;  // m4 L4^2 + J4
  double j_top_ = 0.0;   // J_eq,lon + m4 L4^2 + J4: the theta-theta entry without cos terms
  double mrl_ = 0.0;     // m4 r L4
  double mgl_ = 0.0;     // m4 g L4
  // Linear model (2.24): theta'' = a_th theta + b_th tau, phi'' = a_ph theta + b_ph tau.
  double a_th_ = 0.0, b_th_ = 0.0, a_ph_ = 0.0, b_ph_ = 0.0;
  double tau_max_ = 0.0;
  bool linear_ = false;
};

}  // namespace rlx
