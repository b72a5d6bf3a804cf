#pragma once
// Inverted pendulum on a cart whose acceleration is the input: 001 eq. (3.1), Table 3.1.
// State [x, v, theta, omega]; theta = 0 is upright.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

class CartPole final : public Plant {
 public:
  // The registry's description (defaults of Table 3.1). `info()` is the instance's copy,
  // carrying its own parameter values and input bound.
  static const PlantInfo& static_info();
  // params in static_info().params order: m, a, J, d, g, u_max.
  static std::unique_ptr<Plant> make(const std::vector<double>& params);

  explicit CartPole(const std::vector<double>& params);
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  std::vector<double> param_values() const override { return params_; }

 private:
  std::vector<double> params_;
  PlantInfo info_;
  double gma_ = 0.0;      // g m a
  double d_ = 0.0;        // hinge friction
  double ma_ = 0.0;       // m a
  double inertia_ = 0.0;  // a^2 m + J: inertia about the hinge
  double u_max_ = 0.0;
};

}  // namespace rlx
