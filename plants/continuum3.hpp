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

class Continuum3 final : public Plant {
 public:
  static const PlantInfo& static_info();
  // params in static_info().params order: length, kappa_min, kappa_max, rate_max, fd_step.
  static std::unique_ptr<Plant> make(const std::vector<double>& params);

  explicit Continuum3(const std::vector<double>& params);
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  // Sets the tip (x, y) to the forward kinematics of the curvatures.
  void complete_state(double* x) const override;
  std::vector<double> param_values() const override { return params_; }

 private:
  std::vector<double> params_;
  PlantInfo info_;
  double length_ = 0.0, kappa_min_ = 0.0, kappa_max_ = 0.0, rate_max_ = 0.0, h_ = 0.0;
};

}  // namespace rlx
