#include "core/sim/fixed_step_integrator.hpp"

namespace rlx {

EulerIntegrator::EulerIntegrator(int n, int substeps)
    : n_(n), substeps_(substeps), k_(static_cast<std::size_t>(n)) {}

void EulerIntegrator::advance(const Plant& plant, double t, double dt, const double* u, double* x) {
  detail::require_call("euler", plant, n_, dt);
  const double h = dt / substeps_;
  for (int s = 0; s < substeps_; ++s) {
    // t + s*h rather than accumulating t += h keeps the stage times free of drift.
    plant.rhs(t + s * h, x, u, k_.data());
    for (int i = 0; i < n_; ++i) x[i] += h * k_[i];
  }
  stats_.rhs_evals += substeps_;
  stats_.steps += substeps_;
  detail::require_finite("euler", plant, t + dt, x, n_);
}

}  // namespace rlx
