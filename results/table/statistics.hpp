#pragma once
// Small-sample statistics for sweep tables: Student-t confidence intervals and a seeded
// percentile bootstrap of a difference of means.
#include <cstdint>
#include <vector>

namespace rlx {

double mean_of(const std::vector<double>& v);
// Sample standard deviation (n - 1); 0 for fewer than 2 values.
double sample_std(const std::vector<double>& v);
// Two-sided 97.5 % quantile of Student's t with `dof` degrees of freedom (dof >= 1).
double student_t975(int dof);
// Half-width of the 95 % confidence interval of the mean: t_{0.975, n-1} s / sqrt(n).
// NaN for fewer than 2 values.
double ci95_half_width(const std::vector<double>& v);

struct Interval {
  double lo = 0.0, hi = 0.0;
};
// Percentile bootstrap 95 % interval of mean(a) - mean(b): each resample draws len(a)
// values from a and len(b) from b with replacement (seeds resampled independently).
// Deterministic for a given seed. NaNs when either sample is empty.
Interval bootstrap_mean_diff_ci95(const std::vector<double>& a, const std::vector<double>& b,
                                  std::uint64_t seed, int resamples = 2000);

}  // namespace rlx
