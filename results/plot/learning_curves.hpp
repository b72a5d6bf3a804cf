#pragma once
// Learning curves of `rlx plot curves` and `rlx report`: the greedy evaluation return
// (evals.csv mean_return) against environment steps, as the mean over seeds with a 95 %
// Student-t confidence band of that mean, one curve per setting.
#include <string>
#include <vector>

#include "results/plot/plot_figure.hpp"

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
  // mean -/+ t_{0.975, n-1} s / sqrt(n) (results/table/statistics.hpp); lo = hi = mean for n = 1.
  double lo = 0.0, hi = 0.0;
};

struct LearningCurve {
  std::string label;  // "" for a train run; the varied values of a sweep setting
  std::vector<SeedCurve> seeds;
  std::vector<CurvePoint> points;  // ascending steps: every step any seed evaluated at
};

// Which file and columns a curve is read from: the evaluation return against steps
// (evals.csv, the default) or a recorded fit's loss against its epochs (fit_curves.csv).
struct CurveSource {
  std::string file = "evals.csv", x = "steps", y = "mean_return";
  std::string x_label = "environment steps", y_label = "evaluation return";
  // A file with several curves per seed (fit_curves.csv: one per recorded fit) keeps the
  // rows whose `group` column equals group_value, or those of its last group when
  // group_value < 0. "" keeps every row.
  std::string group;
  double group_value = -1;
};
// fit_curves.csv's `column` (val_loss or loss) against epoch, for the fit recorded at
// training step `fit` (< 0: each seed's last recorded fit).
CurveSource fit_curve_source(const std::string& column, long fit);

// The mean and band at each step over the seeds that evaluated there. Pure.
std::vector<CurvePoint> curve_over_seeds(const std::vector<SeedCurve>& seeds);

// DIR is a train run (DIR/seed<k>/evals.csv), one trial (DIR/evals.csv) or a sweep
// (DIR/trials/s<NNN>_<values>/seed<k>/evals.csv: one curve per setting, labelled by the
// values). Throws std::runtime_error naming the directory or file when none is found or a
// file lacks the steps / mean_return columns.
std::vector<LearningCurve> read_learning_curves(const std::string& dir,
                                                const CurveSource& source = {});

Figure learning_curve_figure(const std::vector<LearningCurve>& curves, const std::string& title,
                             const CurveSource& source = {});

}  // namespace rlx
