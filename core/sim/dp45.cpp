#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/sim/dp45_integrator.hpp"
#include "core/sim/fixed_step_integrator.hpp"

namespace rlx {
namespace {

// Dormand-Prince 5(4) tableau (Hairer, Norsett & Wanner, Table II.5.2).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
// 5th-order weights; they are also row 7 of the tableau (FSAL).
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                 b6 = 11.0 / 84;
// b - b_hat: the embedded error estimate.
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;

// PI controller constants of DOPRI5: safety factor, step ratio limits, exponents.
constexpr double kSafety = 0.9;
constexpr double kFacMin = 0.2;   // h_new >= 0.2 h
constexpr double kFacMax = 10.0;  // h_new <= 10 h
constexpr double kBeta = 0.04;
constexpr double kExpo1 = 0.2 - kBeta * 0.75;
constexpr double kEps = std::numeric_limits<double>::epsilon();

bool all_finite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace

Dp45Integrator::Dp45Integrator(int n, double rtol, double atol, double max_step)
    : n_(n), rtol_(rtol), atol_(atol), max_step_(max_step) {
  for (auto* v : {&k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &y_new_, &tmp_})
    v->assign(static_cast<std::size_t>(n), 0.0);
}

void Dp45Integrator::reset() {
  h_guess_ = 0.0;
  err_old_ = 1e-4;
}

// Hairer's HINIT: a step from the sizes of x, f(x) and a finite-difference estimate of the
// second derivative, such that the local error of an explicit Euler step is ~0.01.
// Uses one rhs evaluation (k1_ holds f(t, x) on entry, k2_/tmp_ are scratch).
double Dp45Integrator::initial_step(const Plant& plant, double t, double hmax, const double* u,
                                    const double* x) {
  double dnf = 0.0, dny = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double sk = atol_ + rtol_ * std::abs(x[i]);
    dnf += (k1_[i] / sk) * (k1_[i] / sk);
    dny += (x[i] / sk) * (x[i] / sk);
  }
  double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : 0.01 * std::sqrt(dny / dnf);
  h = std::min(h, hmax);
  for (int i = 0; i < n_; ++i) tmp_[i] = x[i] + h * k1_[i];
  plant.rhs(t + h, tmp_.data(), u, k2_.data());
  ++stats_.rhs_evals;
  double der2 = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double sk = atol_ + rtol_ * std::abs(x[i]);
    der2 += ((k2_[i] - k1_[i]) / sk) * ((k2_[i] - k1_[i]) / sk);
  }
  der2 = std::sqrt(der2) / h;
  const double der12 = std::max(std::abs(der2), std::sqrt(dnf));
  const double h1 = der12 <= 1e-15 ? std::max(1e-6, h * 1e-3) : std::pow(0.01 / der12, 0.2);
  const double h0 = std::min({100.0 * h, h1, hmax});
  return std::isfinite(h0) && h0 > 0.0 ? h0 : hmax;
}

// RMS of the embedded error estimate (in tmp_) scaled by atol + rtol * max(|x|, |x_new|);
// infinite when the trial step produced a non-finite state, so the step is rejected.
double Dp45Integrator::error_norm(const double* x) const {
  double sum = 0.0;
  for (int i = 0; i < n_; ++i) {
    if (!std::isfinite(y_new_[i])) return std::numeric_limits<double>::infinity();
    const double sk = atol_ + rtol_ * std::max(std::abs(x[i]), std::abs(y_new_[i]));
    sum += (tmp_[i] / sk) * (tmp_[i] / sk);
  }
  return n_ > 0 ? std::sqrt(sum / n_) : 0.0;
}

void Dp45Integrator::dopri_step(const Plant& plant, double tc, double hs, double t_new,
                                const double* u, const double* x) {
  const double* k1 = k1_.data();
  double* k2 = k2_.data();
  double* k3 = k3_.data();
  double* k4 = k4_.data();
  double* k5 = k5_.data();
  double* k6 = k6_.data();
  double* k7 = k7_.data();
  double* y = y_new_.data();
  double* w = tmp_.data();
  for (int i = 0; i < n_; ++i) w[i] = x[i] + hs * a21 * k1[i];
  plant.rhs(tc + c2 * hs, w, u, k2);
  for (int i = 0; i < n_; ++i) w[i] = x[i] + hs * (a31 * k1[i] + a32 * k2[i]);
  plant.rhs(tc + c3 * hs, w, u, k3);
  for (int i = 0; i < n_; ++i) w[i] = x[i] + hs * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
  plant.rhs(tc + c4 * hs, w, u, k4);
  for (int i = 0; i < n_; ++i)
    w[i] = x[i] + hs * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
  plant.rhs(tc + c5 * hs, w, u, k5);
  for (int i = 0; i < n_; ++i)
    w[i] = x[i] + hs * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
  plant.rhs(tc + hs, w, u, k6);
  for (int i = 0; i < n_; ++i)
    y[i] = x[i] + hs * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
  plant.rhs(t_new, y, u, k7);
  stats_.rhs_evals += 6;
  for (int i = 0; i < n_; ++i)
    w[i] = hs * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
}

void Dp45Integrator::advance(const Plant& plant, double t, double dt, const double* u, double* x) {
  detail::require_call("dp45", plant, n_, dt);
  detail::require_finite("dp45", plant, t, x, n_);
  const double t_end = t + dt;
  const double hmax = max_step_ > 0.0 ? std::min(max_step_, dt) : dt;
  double* k1 = k1_.data();
  double* k7 = k7_.data();
  const double* y = y_new_.data();

  // u was held differently in the last period, so FSAL's k7 does not carry over.
  plant.rhs(t, x, u, k1);
  ++stats_.rhs_evals;
  if (!all_finite(k1, n_))
    throw IntegrationError(fmt::format(
        "dp45: the rhs of plant '{}' is not finite at t={} (state finite)", plant.info().name, t));

  double h = h_guess_ > 0.0 ? std::min(h_guess_, hmax) : initial_step(plant, t, hmax, u, x);
  double tc = t;
  bool rejected_last = false;
  for (long n_steps = 0;; ++n_steps) {
    if (n_steps >= kMaxStepsPerPeriod)
      throw IntegrationError(fmt::format(
          "dp45: more than {} steps in one control period at t={} (h={:g}); the plant may be "
          "stiff (try cvode) or rtol/atol too tight",
          kMaxStepsPerPeriod, tc, h));
    // Stretch by up to 1% rather than leave a sliver step before t_end (as DOPRI5 does).
    const bool last = tc + 1.01 * h >= t_end;
    const double hs = last ? t_end - tc : h;
    if (hs <= 10.0 * kEps * std::max(std::abs(tc), std::abs(t_end)))
      throw IntegrationError(fmt::format(
          "dp45: step size underflow at t={} (h={:g}) for plant '{}'; the solution is probably "
          "blowing up (finite-time singularity) or the plant is extremely stiff",
          tc, hs, plant.info().name));

    const double t_new = last ? t_end : tc + hs;
    dopri_step(plant, tc, hs, t_new, u, x);
    double err = error_norm(x);
    if (!all_finite(k7, n_)) err = std::numeric_limits<double>::infinity();

    if (err <= 1.0) {
      // PI control with Lund stabilisation: h_new = h * err^-(0.2 - 0.75 beta) * err_old^beta.
      const double fac11 = std::pow(err, kExpo1);
      double fac = fac11 / std::pow(err_old_, kBeta) / kSafety;
      fac = std::clamp(fac, 1.0 / kFacMax, 1.0 / kFacMin);
      double h_new = hs / fac;
      if (rejected_last) h_new = std::min(h_new, hs);  // no growth right after a rejection
      err_old_ = std::max(err, 1e-4);
      rejected_last = false;
      ++stats_.steps;
      for (int i = 0; i < n_; ++i) x[i] = y[i];
      std::swap(k1_, k7_);  // FSAL: f(t_new, y_new) is the next step's first stage
      k1 = k1_.data();
      k7 = k7_.data();
      tc = t_new;
      if (last) {
        // The final step may have been cut short to land on t_end; keep the controller's
        // full-step proposal rather than one grown from the shortened step.
        h_guess_ = std::min(std::max(h_new, h), hmax);
        break;
      }
      h = std::min(h_new, hmax);
    } else {
      // Rejected: shrink using the error alone (no PI memory), at most by kFacMin.
      const double shrink = std::isfinite(err)
                                ? std::min(1.0 / kFacMin, std::pow(err, kExpo1) / kSafety)
                                : 1.0 / kFacMin;
      h = hs / shrink;
      rejected_last = true;
      ++stats_.rejected_steps;
    }
  }
  detail::require_finite("dp45", plant, t_end, x, n_);
}

}  // namespace rlx
