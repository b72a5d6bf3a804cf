#pragma once
// Three-section planar constant-curvature continuum robot, kinematic model of seed 003:
// x' = J(kappa) kappa' (eq. 3) with J by central differences of the forward kinematics.
// State [kappa1, kappa2, kappa3, x, y] (x, y = tip); inputs dkappa1..3.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

namespace continuum {

using Jacobian = Eigen::Matrix<double, 2, 3>;

// Tip position. Base at (0, 0) pointing along +y; positive curvature bends counter-clockwise
// (towards -x). Each section of length `length` is an arc of constant curvature.
Eigen::Vector2d forward_kinematics(const Eigen::Vector3d& kappa, double length = 0.1);

// d(tip)/d(kappa) in closed form (for tests and reference).
Jacobian analytic_jacobian(const Eigen::Vector3d& kappa, double length = 0.1);

// d(tip)/d(kappa) by central differences with step h, as the paper computes it.
Jacobian numerical_jacobian(const Eigen::Vector3d& kappa, double length = 0.1, double h = 1e-6);

}  // namespace continuum

// Seed 003, Table 1 (the defaults).
struct Continuum3Params {
  double length = 0.1;      // length of each section [m]
  double kappa_min = 4.0;   // [1/m]
  double kappa_max = 16.0;  // [1/m]
  double rate_max = 1.0;    // curvature-rate limit [1/(m s)]
  double fd_step = 1e-6;    // central-difference step of the Jacobian [1/m]
};

class Continuum3 final : public Plant {
 public:
  static const PlantInfo& static_info();
  static const Schema<Continuum3Params>& schema();
  static std::unique_ptr<Plant> make(const OptionValues& values);

  // Throws ConfigError("plant.params.kappa_max") unless kappa_min < kappa_max.
  explicit Continuum3(const Continuum3Params& p = {});
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  // Sets the tip (x, y) to the forward kinematics of the curvatures.
  void complete_state(double* x) const override;
  OptionValues param_values() const override { return schema().write(p_); }

 private:
  Continuum3Params p_;
  PlantInfo info_;
  double length_ = 0.0, kappa_min_ = 0.0, kappa_max_ = 0.0, rate_max_ = 0.0, h_ = 0.0;
};

}  // namespace rlx
