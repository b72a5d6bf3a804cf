#pragma once
// MEUR unicycle, longitudinal (pitch) axis: body on the drive wheel, 002 eqs. (2.18)-(2.24).
// State [theta_p, dtheta_p, phi_dw, dphi_dw]; theta_p = 0 upright.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

// 002 Table 2.1 (the defaults); m4 = m1 + m2 (not in the table).
struct MeurLongitudinalParams {
  double m3 = 0.115;      // drive-wheel mass [kg]
  double m4 = 7.0;        // body + reaction wheel [kg]
  double J3 = 0.0001;     // drive-wheel inertia [kg m^2]
  double J4 = 0.122;      // longitudinal frame inertia [kg m^2]
  double L4 = 0.21;       // [m]
  double r = 0.05;        // drive-wheel radius [m]
  double g = 9.81;        // [m/s^2]
  double tau_max = 1.25;  // motor torque limit [N m]
  bool linear = false;    // the linearised model (2.24)
};

class MeurLongitudinal final : public Plant {
 public:
  static const PlantInfo& static_info();
  static const Schema<MeurLongitudinalParams>& schema();
  static std::unique_ptr<Plant> make(const OptionValues& values);

  // Throws ConfigError("plant.params.r") when the mass matrix of (2.20) is singular.
  explicit MeurLongitudinal(const MeurLongitudinalParams& p = {});
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  OptionValues param_values() const override { return schema().write(p_); }

 private:
  MeurLongitudinalParams p_;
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
