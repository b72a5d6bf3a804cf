#pragma once
// A test plant with an exact answer: a frictionless double integrator x' = v, v' = u with the
// input bounded to [-2, 2]. RK4 integrates it exactly for a piecewise constant input (x is
// quadratic in t on each step). Its one parameter k = 3 does nothing but is a variable of the
// env like every plant parameter.
#include <memory>

#include "core/env/env.hpp"

namespace rlx::test {

class DoubleIntegrator final : public Plant {
 public:
  static const PlantInfo& spec() {
    static const PlantInfo p = [] {
      PlantInfo i;
      i.name = "double_integrator";
      i.states = {{"x", "m", "position"}, {"v", "m/s", "velocity"}};
      i.inputs = {{"u", "m/s^2", "acceleration", -2.0, 2.0}};
      i.params = {{"k", OptionKind::number, "3", "unused gain", -kInf, kInf, "-", {}, false}};
      i.default_integrator = "rk4";
      return i;
    }();
    return p;
  }
  const PlantInfo& info() const override { return spec(); }
  void rhs(double, const double* x, const double* u, double* dx) const override {
    dx[0] = x[1];
    dx[1] = u[0];
  }
  OptionValues param_values() const override { return {{"k", "3"}}; }
};

// An env on the double integrator, integrated by RK4 with one substep of dt.
inline std::unique_ptr<Env> make_double_integrator_env(const EnvConfig& cfg, double dt) {
  IntegratorConfig ic;
  ic.method = "rk4";
  ic.substeps = 1;
  return std::make_unique<Env>(std::make_unique<DoubleIntegrator>(),
                               make_integrator(ic, DoubleIntegrator::spec()), dt, cfg);
}

}  // namespace rlx::test
