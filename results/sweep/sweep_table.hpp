#pragma once
// The grouped tables of `rlx sweep`: one row per setting of a grid, for each metric the
// mean, sample standard deviation, 95 % confidence half-width (Student t), n, min and max
// over the setting's successful trials, and optionally the difference of means to a
// baseline setting with a bootstrap 95 % interval (resampling seeds), so a reader sees
// which differences are real. Pure: text in memory, no files.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rlx {

struct SweepTableInput {
  std::string title;                               // heading of table.md (the grid's name)
  std::vector<std::string> keys;                   // varied keys, in grid order
  std::vector<std::vector<std::string>> settings;  // per setting: one value text per key
  std::vector<std::string> metrics;                // metric names
  // table.rows: the keys that lead each row and set the row order (a subset of keys);
  // empty = all keys in grid order.
  std::vector<std::string> rows;
  // table.baseline: key -> value text. A setting's baseline is the setting whose values
  // equal these on the named keys and equal its own on every other key. Empty = none.
  std::vector<std::pair<std::string, std::string>> baseline;
  // values[s][m]: metric m of the successful trials of setting s, in seed order.
  std::vector<std::vector<std::vector<double>>> values;
  // table.best ("best of k trainings"): the metric that picks each setting's best trial
  // (empty = none) and whether the lowest value wins. The table then carries best.seed and,
  // per metric, m.best: that trial's value, beside the mean over all of them.
  std::string best_by;
  bool best_lowest = false;
  // Per setting, its successful trials in seed order: the seed and every metric (NaN where
  // undefined). Needed only with best_by (values loses which trial a number came from).
  std::vector<std::vector<std::uint64_t>> trial_seeds;
  std::vector<std::vector<std::vector<double>>> trial_values;  // [setting][trial][metric]
  std::vector<int> trials;  // per setting: trials recorded (ok + failed)
  std::vector<int> failed;  // per setting: trials recorded as failed
  std::uint64_t bootstrap_seed = 20240611;
  int bootstrap_resamples = 2000;
};

struct SweepTables {
  std::string csv;  // table.csv
  std::string md;   // table.md
};

// Throws std::invalid_argument when rows or baseline name a key that is not varied, or the
// baseline matches no setting.
SweepTables build_sweep_tables(const SweepTableInput& in);

}  // namespace rlx
