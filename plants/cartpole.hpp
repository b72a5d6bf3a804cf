#pragma once
// Inverted pendulum on a cart whose acceleration is the input: 001 eq. (3.1), Table 3.1.
// State [x, v, theta, omega]; theta = 0 is upright.
#include <memory>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

// Table 3.1 (the defaults).
struct CartPoleParams {
  double m = 0.3553;    // pendulum mass [kg]
  double a = 0.42;      // hinge to centre of mass [m]
  double J = 0.03614;   // inertia about the centre of mass [kg m^2]
  double d = 0.005;     // hinge friction [N m s]
  double g = 9.81;      // [m/s^2]
  double u_max = 10.0;  // cart acceleration limit [m/s^2]
};

class CartPole final : public Plant {
 public:
  // The registry's description (defaults of Table 3.1). `info()` is the instance's copy,
  // carrying its own parameter values and input bound.
  static const PlantInfo& static_info();
  static const Schema<CartPoleParams>& schema();
  static std::unique_ptr<Plant> make(const OptionValues& values);

  explicit CartPole(const CartPoleParams& p = {});
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  OptionValues param_values() const override { return schema().write(p_); }

 private:
  CartPoleParams p_;
  PlantInfo info_;
  double gma_ = 0.0;      // g m a
  double d_ = 0.0;        // hinge friction
  double ma_ = 0.0;       // m a
  double inertia_ = 0.0;  // a^2 m + J: inertia about the hinge
  double u_max_ = 0.0;
};

}  // namespace rlx
