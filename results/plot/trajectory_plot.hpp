#pragma once
// Trajectory figures of `rlx plot trajectory` and `rlx report`: the columns of one or more
// trajectory CSVs (rlx simulate) against time, one panel per variable, the files overlaid.
#include <map>
#include <string>
#include <vector>

#include "results/plot/plot_figure.hpp"

namespace rlx {

using UnitTable = std::map<std::string, std::string>;  // column -> unit ("" = none)

// units.csv (header `column,unit`); throws std::runtime_error naming the file when it lacks
// those columns.
UnitTable read_units_csv(const std::string& path);

// The units of a scenario's plant (PlantInfo: states and inputs), plus t in s. Throws the
// loader's ScenarioError for a bad scenario.
UnitTable scenario_units(const std::string& scenario_file);

struct TrajectoryFile {
  std::string path;
  std::string label;  // legend entry: the file stem unless given
};

struct TrajectoryPlotOptions {
  // Columns to draw, in this order; empty = every column but t, reward and obs:... (the
  // states and inputs rlx simulate writes).
  std::vector<std::string> vars;
  UnitTable units;  // axis units; a column without one gets a bare label
  std::string title;
};

// Each file's lines take the palette colour of its label (palette_slots: the labels in
// alphabetical order), whatever the order of `files`. Throws std::runtime_error naming the
// file when one lacks a t column or a requested variable (with the nearest column), or has
// no rows.
Figure trajectory_figure(const std::vector<TrajectoryFile>& files,
                         const TrajectoryPlotOptions& options);

// The units for trajectories in `dir`: dir/units.csv when it exists, else those of
// `scenario_file` when given, else none.
UnitTable units_for(const std::string& dir, const std::string& scenario_file);

}  // namespace rlx
