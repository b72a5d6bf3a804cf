#pragma once
// `rlx diff A.csv B.csv`: compares two result tables so that CI catches a change that moves
// results. Rows are matched by key columns (or by position when none are named), numeric
// cells compared within |a - b| <= atol + rtol * max(|a|, |b|), text cells exactly. Columns
// that measure time (names containing "wall" or "time", or ending in "per_s") are skipped
// unless named in `include`, because they differ from run to run by nature.
#include <string>
#include <vector>

#include "results/table/csv.hpp"

namespace rlx {

struct DiffOptions {
  double rtol = 1e-9;
  double atol = 0.0;
  std::vector<std::string> keys;     // columns that identify a row; empty = row position
  std::vector<std::string> include;  // time columns to compare anyway
};

struct CellDifference {
  std::string row;  // "key=value,..." or "row N"
  std::string column;
  std::string a, b;
};

// Throws std::invalid_argument for a key column that one of the tables lacks.
std::vector<CellDifference> diff_tables(const CsvTable& a, const CsvTable& b,
                                        const DiffOptions& opt);

bool is_time_column(const std::string& name);

}  // namespace rlx
