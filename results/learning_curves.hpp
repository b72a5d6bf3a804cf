#pragma once
// Learning curves of `rlx plot curves` and `rlx report`: the greedy evaluation return
// (evals.csv mean_return) against environment steps, as the mean over seeds with a 95 %
// Student-t confidence band of that mean, one curve per setting.
#include <string>
#include <vector>

#include "results/plot_figure.hpp"

namespace rlx {

// One seed's evaluations: (steps, mean_return) in file order.
struct SeedCurve {
  std::string seed_dir;  // the seed<k> directory it was read from
  std::vector<double> steps, returns;
};

struct CurvePoint {
  double steps = 0.0;
  int n = 0;          // seeds with an evaluation at this step
  double mean = 0.0;  // mean over those seeds
  // mean -/+ t_{0.975, n-1} s / sqrt(n) (results/statistics.hpp); lo = hi = mean for n = 1.
  double lo = 0.0, hi = 0.0;
};

struct LearningCurve {
  std::string label;  // "" for a train run; the varied values of a sweep setting
  std::vector<SeedCurve> seeds;
  std::vector<CurvePoint> points;  // ascending steps: every step any seed evaluated at
};

// The mean and band at each step over the seeds that evaluated there. Pure.
std::vector<CurvePoint> curve_over_seeds(const std::vector<SeedCurve>& seeds);

// DIR is a train run (DIR/seed<k>/evals.csv), one trial (DIR/evals.csv) or a sweep
// (DIR/trials/s<NNN>_<values>/seed<k>/evals.csv: one curve per setting, labelled by the
// values). Throws std::runtime_error naming the directory or file when none is found or a
// file lacks the steps / mean_return columns.
std::vector<LearningCurve> read_learning_curves(const std::string& dir);

Figure learning_curve_figure(const std::vector<LearningCurve>& curves, const std::string& title);

}  // namespace rlx
