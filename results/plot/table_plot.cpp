#include "results/plot/table_plot.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/config/names.hpp"
#include "results/table/csv_column.hpp"

namespace rlx {

std::vector<std::string> table_metrics(const CsvTable& table) {
  std::vector<std::string> out;
  const std::string suffix = ".mean";
  for (const auto& c : table.header)
    if (c.size() > suffix.size() && c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.push_back(c.substr(0, c.size() - suffix.size()));
  return out;
}

Figure table_figure(const CsvTable& table, const std::string& file, const std::string& metric,
                    const std::string& title) {
  const std::vector<std::string> metrics = table_metrics(table);
  if (std::find(metrics.begin(), metrics.end(), metric) == metrics.end())
    throw std::runtime_error(file + ": " + unknown_name_message("metric", metric, metrics));
  const std::size_t trials = column_index(table, "trials", file);
  if (trials == 0) throw std::runtime_error(file + ": no key columns before 'trials'");
  const std::size_t mean = column_index(table, metric + ".mean", file);
  const std::size_t ci = column_index(table, metric + ".ci95", file);
  const std::size_t n = column_index(table, metric + ".n", file);

  PlotPanel panel;
  panel.x_label = metric + " (mean, 95 % interval)";
  PlotSeries s;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    std::string label;
    for (std::size_t k = 0; k < trials; ++k) {
      std::string key = table.header[k];
      const auto dot = key.rfind('.');
      if (dot != std::string::npos) key = key.substr(dot + 1);  // learner.lr -> lr
      label += (k ? " " : "") + key + "=" + row[k];
    }
    label += " (n=" + row[n] + ")";
    panel.categories.push_back(label);
    const double m = cell_number(row[mean]);
    const double half = cell_number(row[ci]);  // blank (n < 2): the point alone
    s.x.push_back(static_cast<double>(r));
    s.y.push_back(m);
    s.lo.push_back(m - half);
    s.hi.push_back(m + half);
  }
  panel.series.push_back(std::move(s));
  Figure f;
  f.title = title;
  f.panel_height = std::max(220, 110 + 42 * static_cast<int>(table.rows.size()));
  f.panels.push_back(std::move(panel));
  return f;
}

}  // namespace rlx
