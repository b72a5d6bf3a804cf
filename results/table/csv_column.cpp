#include "results/table/csv_column.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/config/names.hpp"

namespace rlx {

std::size_t column_index(const CsvTable& table, const std::string& name, const std::string& file) {
  for (std::size_t i = 0; i < table.header.size(); ++i)
    if (table.header[i] == name) return i;
  throw std::runtime_error(file + ": no column '" + name + "'" + did_you_mean(name, table.header) +
                           "; columns: " + join_names(table.header));
}

double cell_number(const std::string& cell) {
  double v = std::numeric_limits<double>::quiet_NaN();
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, v);
  if (ec != std::errc() || ptr != end) return std::numeric_limits<double>::quiet_NaN();
  return v;
}

std::vector<double> column_numbers(const CsvTable& table, std::size_t column) {
  std::vector<double> out;
  out.reserve(table.rows.size());
  for (const auto& row : table.rows)
    out.push_back(column < row.size() ? cell_number(row[column])
                                      : std::numeric_limits<double>::quiet_NaN());
  return out;
}

}  // namespace rlx
