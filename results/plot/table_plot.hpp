#pragma once
// The dot chart of `rlx plot table`: one metric of a sweep's table.csv, one row per
// setting, the mean with its 95 % Student-t interval (mean -/+ ci95).
#include <string>
#include <vector>

#include "results/plot/plot_figure.hpp"
#include "results/table/csv.hpp"

namespace rlx {

// The metrics a table.csv reports: the names before ".mean".
std::vector<std::string> table_metrics(const CsvTable& table);

// Throws std::runtime_error naming the file and the nearest metric when `metric` is not in
// the table, or when the table has no key columns (those before `trials`).
Figure table_figure(const CsvTable& table, const std::string& file, const std::string& metric,
                    const std::string& title);

}  // namespace rlx
