#include "results/table/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/random/rng.hpp"

namespace rlx {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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
  // Boost's quantile inverts the incomplete beta function to full double precision.
  return boost::math::quantile(boost::math::students_t_distribution<double>(dof), 0.975);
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
