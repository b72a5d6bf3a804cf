// rlx report for a sweep: the table and its charts, the curves, each setting's scenario.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "results/plot/plot_figure.hpp"
#include "results/plot/table_plot.hpp"
#include "results/plot/trajectory_plot.hpp"
#include "results/report/html.hpp"
#include "results/report/report_parts.hpp"
#include "results/table/csv_column.hpp"
#include "results/table/diff.hpp"
#include "results/table/statistics.hpp"

namespace rlx::report {

std::string sweep_body(const fs::path& dir) {
  std::string html;
  std::string name = dir.filename().string();
  if (fs::exists(dir / "sweep.json")) {
    const nlohmann::json j = read_json(dir / "sweep.json");
    name = j.value("name", name);
    std::string keys;
    for (const auto& k : j.value("keys", nlohmann::json::array()))
      keys += (keys.empty() ? "" : ", ") + cell_of(k);
    html += "<p>Sweep <b>" + html_escape(name) + "</b> of grid <code>" +
            html_escape(j.value("grid", "")) +
            "</code>: " + std::to_string(j.value("settings", nlohmann::json::array()).size()) +
            " settings of " + html_escape(keys) + " x " +
            std::to_string(j.value("seeds", nlohmann::json::array()).size()) + " seeds.</p>\n";
  }
  if (fs::exists(dir / "table.csv")) {
    const std::string file = (dir / "table.csv").string();
    const CsvTable table = read_csv_file(file);
    const std::size_t trials = column_index(table, "trials", file);
    // The compact table: keys, trial counts, each metric as mean ± ci95 and its comparison
    // with the baseline when the grid names one; table.csv in full below it.
    std::vector<std::string> header(table.header.begin(),
                                    table.header.begin() + static_cast<long>(trials) + 2);
    const std::vector<std::string> metrics = table_metrics(table);
    for (const auto& m : metrics) header.push_back(m + " (mean ± ci95)");
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : table.rows) {
      std::vector<std::string> row(r.begin(), r.begin() + static_cast<long>(trials) + 2);
      for (const auto& m : metrics) {
        std::string cell = format_number(cell_number(r[column_index(table, m + ".mean", file)]));
        const std::string ci = r[column_index(table, m + ".ci95", file)];
        if (!ci.empty()) cell += " ± " + format_number(cell_number(ci));
        const auto vs = std::find(table.header.begin(), table.header.end(), m + ".vs_baseline");
        if (vs != table.header.end() && !r[vs - table.header.begin()].empty())
          cell += " (" + r[vs - table.header.begin()] + ")";
        row.push_back(cell);
      }
      rows.push_back(row);
    }
    std::string body = html_table("table-sweep", header, rows);
    body += "<details><summary>table.csv in full</summary>\n" +
            html_table("table-sweep-full", table) + "</details>\n";
    for (std::size_t i = 0; i < metrics.size(); ++i)
      body += html_png_figure(
          "plot-table-" + std::to_string(i),
          render_figure(table_figure(table, file, metrics[i], metrics[i]), PlotFormat::png),
          metrics[i] + " per setting: mean over seeds with its 95 % Student-t interval.");
    html += section("table", "Table", body);
  }
  const std::vector<LearningCurve> curves = read_learning_curves(dir.string());
  html += section("curves", "Learning curves", curves_figure(curves, name));
  std::vector<fs::path> seed_dirs;
  for (const auto& group : sorted_subdirs(dir / "trials"))
    for (const auto& seed : sorted_subdirs(group)) seed_dirs.push_back(seed);
  html += updates_section(dir, seed_dirs);
  const fs::path first_config =
      curves.front().seeds.empty()
          ? fs::path()
          : fs::path(curves.front().seeds.front().seed_dir) / "config.yaml";
  for (const auto& sim : simulate_dirs(dir)) html += simulate_section(sim, first_config.string());
  std::string scenarios;
  for (const auto& group : sorted_subdirs(dir / "trials")) {
    const auto seeds = sorted_subdirs(group);
    if (seeds.empty() || !fs::exists(seeds.front() / "config.yaml")) continue;
    scenarios +=
        "<details><summary>" + html_escape(group.filename().string()) + "</summary>\n" +
        pre("scenario-" + group.filename().string(), read_text(seeds.front() / "config.yaml")) +
        "</details>\n";
  }
  html += section("scenario", "Resolved scenario per setting", scenarios);
  if (fs::exists(dir / "results.csv"))
    html += section("seeds", "Per-trial results (results.csv)",
                    html_table("table-results", read_csv_file((dir / "results.csv").string())));
  return html;
}

}  // namespace rlx::report
