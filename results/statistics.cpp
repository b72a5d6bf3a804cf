#include "results/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/random/rng.hpp"

namespace rlx {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A(t | dof) = P(|T| <= t) for integer dof, by the finite series of Abramowitz & Stegun
// 26.7.3 (odd dof) and 26.7.4 (even dof), theta = atan(t / sqrt(dof)). It is exact up to
// rounding (no special-function approximation); all terms are positive, so no cancellation.
double t_two_sided_cdf(double t, int dof) {
  const double nu = dof;
  const double r = std::sqrt(nu + t * t);
  const double sin_t = t / r, cos_t = std::sqrt(nu) / r, c2 = cos_t * cos_t;
  if (dof % 2 == 0) {
    // sin(theta) [1 + 1/2 cos^2 + (1 3)/(2 4) cos^4 + ... + cos^(dof-2) term]
    double term = 1.0, sum = 1.0;
    for (int k = 1; 2 * k <= dof - 2; ++k) {
      term *= c2 * (2.0 * k - 1.0) / (2.0 * k);
      sum += term;
    }
    return sin_t * sum;
  }
  // 2/pi [theta + sin(theta) (cos + 2/3 cos^3 + ... + cos^(dof-2) term)]; dof = 1: 2 theta/pi.
  double sum = 0.0;
  if (dof > 1) {
    double term = cos_t;
    sum = term;
    for (int k = 1; 2 * k + 1 <= dof - 2; ++k) {
      term *= c2 * (2.0 * k) / (2.0 * k + 1.0);
      sum += term;
    }
  }
  const double theta = std::atan2(t, std::sqrt(nu));
  return 2.0 / std::numbers::pi * (theta + sin_t * sum);
}

// Cornish-Fisher expansion of the t quantile around the normal quantile z (A&S 26.7.5),
// truncated after the dof^-3 term; the first omitted term is about 1.6 / dof^4.
double t975_cornish_fisher(int dof) {
  const double z = 1.959963984540054, nu = dof;
  const double z2 = z * z, z3 = z2 * z, z5 = z3 * z2, z7 = z5 * z2;
  return z + (z3 + z) / (4.0 * nu) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * nu * nu) +
         (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * nu * nu * nu);
}

double mean_of_range(const double* p, std::size_t n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += p[i];
  return sum / static_cast<double>(n);
}

// Sample quantile by linear interpolation between order statistics (Hyndman & Fan 1996,
// definition 7, R's and NumPy's default): h = (N - 1) p, x[floor h] + frac(h) (x[floor h + 1]
// - x[floor h]), with x sorted ascending and indexed from 0.
double quantile_sorted(const std::vector<double>& x, double p) {
  const double h = (static_cast<double>(x.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

}  // namespace

double mean_of(const std::vector<double>& v) {
  return v.empty() ? kNaN : mean_of_range(v.data(), v.size());
}

double sample_std(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  // Two passes: subtracting the mean first avoids the cancellation of sum(x^2) - n mean^2.
  const double m = mean_of(v);
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

double student_t975(int dof) {
  if (dof < 1)
    throw std::invalid_argument("student_t975: dof must be >= 1, got " + std::to_string(dof));
  // Past 1000 dof the series needs > 500 terms per evaluation, while the expansion's error
  // (< 2e-12) is far below anything a confidence interval over seeds can show.
  if (dof > 1000) return t975_cornish_fisher(dof);
  // Bisection of A(t) = 0.95 on [1.9, 13], which brackets t975 for every dof (12.706 at
  // dof 1, decreasing to 1.96). It halves until the bracket cannot shrink: about 55 steps
  // and deterministic, unlike a tolerance-based Newton iteration.
  double lo = 1.9, hi = 13.0;
  for (;;) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (t_two_sided_cdf(mid, dof) < 0.95 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double ci95_half_width(const std::vector<double>& v) {
  if (v.size() < 2) return kNaN;
  const double n = static_cast<double>(v.size());
  return student_t975(static_cast<int>(v.size()) - 1) * sample_std(v) / std::sqrt(n);
}

Interval bootstrap_mean_diff_ci95(const std::vector<double>& a, const std::vector<double>& b,
                                  std::uint64_t seed, int resamples) {
  if (a.empty() || b.empty()) return {kNaN, kNaN};
  if (resamples < 1) throw std::invalid_argument("bootstrap: resamples must be >= 1");
  // One engine for the whole bootstrap; each resample draws len(a) indices into a, then
  // len(b) into b, always in this order, so the interval is a function of (a, b, seed).
  Rng rng(seed);
  std::vector<double> diffs(static_cast<std::size_t>(resamples));
  std::vector<double> ra(a.size()), rb(b.size());
  for (double& d : diffs) {
    for (double& x : ra) x = a[rng.uniform_index(a.size())];
    for (double& x : rb) x = b[rng.uniform_index(b.size())];
    d = mean_of_range(ra.data(), ra.size()) - mean_of_range(rb.data(), rb.size());
  }
  std::sort(diffs.begin(), diffs.end());
  return {quantile_sorted(diffs, 0.025), quantile_sorted(diffs, 0.975)};
}

}  // namespace rlx
