#pragma once
// Reading columns of a CSV by name, for the plot and report builders: a missing column is an
// error naming the file and the nearest column there is.
#include <string>
#include <vector>

#include "results/table/csv.hpp"

namespace rlx {

// Index of `name` in the header; throws std::runtime_error
// "<file>: no column '<name>' (did you mean '<near>'?); columns: ..." otherwise.
std::size_t column_index(const CsvTable& table, const std::string& name, const std::string& file);

// A cell as a number: blank or unparsable text is NaN (an undefined metric, the blank input
// of a trajectory's last row).
double cell_number(const std::string& cell);

// The whole column as numbers.
std::vector<double> column_numbers(const CsvTable& table, std::size_t column);

}  // namespace rlx
