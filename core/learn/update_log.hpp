#pragma once
// The learner's insides as a series: one row per recorded update (every `every`-th update
// of a trial, the first always), holding the env step, the update's 1-based index and the
// learner's own LearnerMetrics (losses, entropy, KL, gradient norm, ...). The trainer keeps
// it and saves it in the checkpoint, so a resumed run's log is the uninterrupted run's;
// results/ writes it as updates.csv and to TensorBoard.
//
// Columns are the union of the metric names in the order they first appeared (TD3 reports
// actor_loss only from its first delayed actor step on); a row lacks a value as NaN.
#include <string>
#include <vector>

#include "core/io/tensor_store.hpp"
#include "core/learn/learner.hpp"

namespace rlx {

class UpdateLog {
 public:
  struct Row {
    long step = 0;               // env steps of the trial when the update ran
    long update = 0;             // 1-based index of the update in the trial
    std::vector<double> values;  // one per column; NaN where the update reported none
  };

  // Appends a row; a metric not seen before adds a column (earlier rows read NaN there).
  void add(long step, long update, const LearnerMetrics& metrics);

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<Row>& rows() const { return rows_; }
  // A row's value of column `c` (NaN when the row predates the column).
  double value(const Row& row, std::size_t c) const;

  // Checkpoint tensors "<prefix>.rows" (rows x (2 + columns), f64) and the column names in
  // the metadata key "rlx.<prefix>.columns" (one per line). load() of a store without them
  // (a checkpoint older than this log) gives an empty log.
  void save(TensorStore& out, const std::string& prefix) const;
  void load(const TensorStore& in, const std::string& prefix);

 private:
  std::vector<std::string> columns_;
  std::vector<Row> rows_;
};

}  // namespace rlx
