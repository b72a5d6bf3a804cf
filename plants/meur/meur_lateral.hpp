#pragma once
// MEUR unicycle, lateral (roll) axis: a reaction-wheel pendulum, 002 eqs. (2.9)-(2.14).
// State [theta_r, dtheta_r, phi_rw, dphi_rw]; theta_r = 0 upright.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

// 002 Table 2.1 (the defaults).
struct MeurLateralParams {
  double m1 = 5.5;       // body mass at height L1 [kg]
  double m2 = 1.5;       // reaction-wheel mass [kg]
  double J1 = 0.086;     // lateral frame inertia [kg m^2]
  double J2 = 0.017;     // reaction-wheel inertia [kg m^2]
  double L1 = 0.18;      // [m]
  double L2 = 0.316;     // [m]
  double g = 9.81;       // [m/s^2]
  double tau_max = 8.0;  // motor torque limit [N m]
  bool linear = false;   // the linearised model (2.14)
};

class MeurLateral final : public Plant {
 public:
  static const PlantInfo& static_info();
  static const Schema<MeurLateralParams>& schema();
  static std::unique_ptr<Plant> make(const OptionValues& values);

  // Throws ConfigError("plant.params.m1") when m1 L1^2 + J1 + m2 L2^2 is not > 0.
  explicit MeurLateral(const MeurLateralParams& p = {});
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  OptionValues param_values() const override { return schema().write(p_); }

 private:
  MeurLateralParams p_;
  PlantInfo info_;
  double inv_M_ = 0.0;   // 1 / (m1 L1^2 + J1 + m2 L2^2)
  double c_ = 0.0;       // (m1 L1 + m2 L2) g
  double inv_J2_ = 0.0;  // 1 / J2
  double tau_max_ = 0.0;
  bool linear_ = false;
};

}  // namespace rlx
