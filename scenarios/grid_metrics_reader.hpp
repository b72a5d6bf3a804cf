#pragma once
// Private to scenarios/: the metrics: and table: sections of a grid file (what a sweep
// reports per trial, and how its table groups and compares them; docs/sweeps.md), and the
// two readers of YAML values the whole grid file uses.
#include <string>
#include <vector>

#include "scenarios/grid.hpp"
#include "scenarios/yaml_reader.hpp"

namespace rlx::scenario_detail {

// A YAML value as one line of flow text, the form used in results.csv and in overrides.
std::string flow_text(const YAML::Node& n);
// `key: value` mapping of --set style overrides (a grid's `set:` or an evaluation's `set:`).
std::vector<std::string> read_overrides(Reader& r, const Entry& e);

// metrics: one name ("eval.mean_return", "train.wall_s", "update.val_loss") or a list of
// names and {name, evaluate, value} maps; distinct names, at least one.
std::vector<MetricSpec> read_grid_metrics(Reader& r, const Entry& e);
// table: rows, baseline and best, against the grid's varied keys (g.keys) and metrics.
void read_grid_table(Reader& r, const Entry& e, Grid& g);

// train.threshold_reached etc. exist only where train.stop_when is set.
void check_stop_metrics(const Reader& r, const Grid& g, const Entry& metrics);
// An evaluation's overrides apply to the trained scenario: check them once, here.
void check_evaluation_overrides(const Reader& r, const Grid& g, const Entry& metrics);

}  // namespace rlx::scenario_detail
