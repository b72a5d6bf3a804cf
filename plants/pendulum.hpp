#pragma once
// Torque-limited pendulum swing-up, the Doya (2000) benchmark named in seed 000:
// m l^2 theta'' = -mu omega + m g l sin(theta) + u, theta = 0 upright.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

// Seed 000's Doya benchmark (the defaults), with g = 9.81.
struct PendulumParams {
  double m = 1.0;      // [kg]
  double l = 1.0;      // hinge to mass [m]
  double g = 9.81;     // [m/s^2]
  double mu = 0.01;    // viscous friction [N m s]
  double u_max = 5.0;  // torque limit [N m]
};

class Pendulum final : public Plant {
 public:
  static const PlantInfo& static_info();
  static const Schema<PendulumParams>& schema();
  static std::unique_ptr<Plant> make(const OptionValues& values);

  explicit Pendulum(const PendulumParams& p = {});
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  OptionValues param_values() const override { return schema().write(p_); }

 private:
  PendulumParams p_;
  PlantInfo info_;
  double g_over_l_ = 0.0;  // g / l
  double inv_ml2_ = 0.0;   // 1 / (m l^2)
  double mu_ = 0.0;
  double u_max_ = 0.0;
};

}  // namespace rlx
