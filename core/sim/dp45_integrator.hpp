#pragma once
// Private to core/sim: adaptive Dormand-Prince 5(4), built through make_integrator().
#include <string>
#include <vector>

#include "core/sim/integrator.hpp"

namespace rlx {

// Dormand & Prince (1980) embedded 5(4) pair with FSAL, local extrapolation (the 5th-order
// solution is propagated) and the PI step-size controller of Hairer, Norsett & Wanner,
// "Solving ODEs I", sec. II.4 (code DOPRI5, beta = 0.04). Each advance() lands exactly on
// t + dt; the step-size proposal is carried over to the next control period (u jumps
// there, so FSAL restarts: k1 is re-evaluated at the start of each period).
class Dp45Integrator final : public Integrator {
 public:
  Dp45Integrator(int n, double rtol, double atol, double max_step);
  void advance(const Plant& plant, double t, double dt, const double* u, double* x) override;
  void reset() override;
  std::vector<double> memory() const override { return {h_guess_, err_old_}; }
  void set_memory(const std::vector<double>& m) override {
    if (m.size() == 2) {
      h_guess_ = m[0];
      err_old_ = m[1];
    }
  }
  const IntegratorStats& stats() const override { return stats_; }
  std::string name() const override { return "dp45"; }

  // A control period needing more steps than this is treated as a failure (the plant is
  // probably stiff: use cvode).
  static constexpr long kMaxStepsPerPeriod = 100000;

 private:
  double initial_step(const Plant& plant, double t, double hmax, const double* u, const double* x);
  double error_norm(const double* x) const;
  // One Dormand-Prince step of size hs from (tc, x): the stages k2..k7 (k7 = f(t_new, y)),
  // the fifth-order solution in y_new_ and the embedded error estimate in tmp_.
  void dopri_step(const Plant& plant, double tc, double hs, double t_new, const double* u,
                  const double* x);

  int n_;
  double rtol_;
  double atol_;
  double max_step_;
  double h_guess_ = 0.0;   // next step proposal; 0 = none (start of an episode)
  double err_old_ = 1e-4;  // previous accepted error, for the PI controller
  std::vector<double> k1_, k2_, k3_, k4_, k5_, k6_, k7_, y_new_, tmp_;
  IntegratorStats stats_;
};

}  // namespace rlx
