#include "results/plot/trajectory_plot.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/sim/plant.hpp"
#include "plants/registry.hpp"
#include "results/table/csv_column.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"

namespace rlx {
namespace fs = std::filesystem;
namespace {

bool drawn_by_default(const std::string& column) {
  return column != "t" && column != "reward" && column.rfind("obs:", 0) != 0;
}

std::string axis_label(const std::string& column, const UnitTable& units) {
  const auto it = units.find(column);
  if (it == units.end() || it->second.empty()) return column;
  return column + " [" + it->second + "]";
}

}  // namespace

UnitTable read_units_csv(const std::string& path) {
  const CsvTable t = read_csv_file(path);
  const std::size_t c = column_index(t, "column", path), u = column_index(t, "unit", path);
  UnitTable units;
  for (const auto& row : t.rows) units[row[c]] = row[u];
  return units;
}

UnitTable scenario_units(const std::string& scenario_file) {
  const Scenario s = load_scenario(scenario_file);
  const PlantInfo info = plant_info(s.plant);  // a registered plant or an ode plant's own
  UnitTable units{{"t", "s"}};
  for (const auto& q : info.states) units[q.name] = q.unit;
  for (const auto& q : info.inputs) units[q.name] = q.unit;
  return units;
}

UnitTable units_for(const std::string& dir, const std::string& scenario_file) {
  const fs::path units_csv = fs::path(dir.empty() ? "." : dir) / "units.csv";
  if (fs::exists(units_csv)) return read_units_csv(units_csv.string());
  if (!scenario_file.empty()) return scenario_units(scenario_file);
  return {};
}

Figure trajectory_figure(const std::vector<TrajectoryFile>& files,
                         const TrajectoryPlotOptions& options) {
  if (files.empty()) throw std::runtime_error("no trajectory CSV given");
  std::vector<CsvTable> tables;
  for (const auto& f : files) {
    tables.push_back(read_csv_file(f.path));
    if (tables.back().rows.empty()) throw std::runtime_error(f.path + ": no rows");
  }
  std::vector<std::string> vars = options.vars;
  if (vars.empty())  // the union of the files' columns, in first-seen order
    for (const auto& t : tables)
      for (const auto& c : t.header)
        if (drawn_by_default(c) && std::find(vars.begin(), vars.end(), c) == vars.end())
          vars.push_back(c);
  if (vars.empty()) throw std::runtime_error(files[0].path + ": no state or input columns");

  // Each file's colour follows its label (the policy: seed0, lqr, ...), not its place, so
  // the report and `rlx plot trajectory` in any file order agree.
  std::vector<std::string> labels;
  for (const auto& f : files) labels.push_back(f.label);
  const std::vector<int> slots = palette_slots(labels);

  Figure fig;
  fig.title = options.title;
  fig.panel_height = 300;
  for (const auto& v : vars) {
    PlotPanel panel;
    panel.x_label = axis_label("t", options.units);
    panel.y_label = axis_label(v, options.units);
    panel.title = v;
    for (std::size_t k = 0; k < files.size(); ++k) {
      const CsvTable& t = tables[k];
      const auto has = [&](const std::string& c) {
        return std::find(t.header.begin(), t.header.end(), c) != t.header.end();
      };
      // A requested variable must be in every file; a default one may be missing from some
      // (a file of another plant), which then simply has no line there.
      if (!options.vars.empty() || has(v) || files.size() == 1)
        (void)column_index(t, v, files[k].path);
      PlotSeries s;
      s.label = files.size() > 1 ? files[k].label : "";
      s.slot = slots[k];
      if (!has(v)) {  // kept empty, so file k has the same colour in every panel
        panel.series.push_back(std::move(s));
        continue;
      }
      s.x = column_numbers(t, column_index(t, "t", files[k].path));
      s.y = column_numbers(t, column_index(t, v, files[k].path));
      panel.series.push_back(std::move(s));
    }
    fig.panels.push_back(std::move(panel));
  }
  return fig;
}

}  // namespace rlx
