#include "core/sim/fixed_step_integrator.hpp"

namespace rlx {

Rk4Integrator::Rk4Integrator(int n, int substeps)
    : n_(n),
      substeps_(substeps),
      k1_(static_cast<std::size_t>(n)),
      k2_(static_cast<std::size_t>(n)),
      k3_(static_cast<std::size_t>(n)),
      k4_(static_cast<std::size_t>(n)),
      tmp_(static_cast<std::size_t>(n)) {}

void Rk4Integrator::advance(const Plant& plant, double t, double dt, const double* u, double* x) {
  detail::require_call("rk4", plant, n_, dt);
  const double h = dt / substeps_;
  double* k1 = k1_.data();
  double* k2 = k2_.data();
  double* k3 = k3_.data();
  double* k4 = k4_.data();
  double* tmp = tmp_.data();
  for (int s = 0; s < substeps_; ++s) {
    const double ts = t + s * h;
    plant.rhs(ts, x, u, k1);
    for (int i = 0; i < n_; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
    plant.rhs(ts + 0.5 * h, tmp, u, k2);
    for (int i = 0; i < n_; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
    plant.rhs(ts + 0.5 * h, tmp, u, k3);
    for (int i = 0; i < n_; ++i) tmp[i] = x[i] + h * k3[i];
    plant.rhs(ts + h, tmp, u, k4);
    for (int i = 0; i < n_; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  stats_.rhs_evals += 4L * substeps_;
  stats_.steps += substeps_;
  detail::require_finite("rk4", plant, t + dt, x, n_);
}

}  // namespace rlx
