#pragma once
// Typed configuration of a sweep grid file (`rlx sweep`): a base scenario, the keys it
// varies (a cartesian product, plus zip groups varied together), the seeds, the metrics to
// report and the table layout. The format is documented in docs/sweeps.md.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/scenario.hpp"

namespace rlx {

// One number a sweep reports per trial.
struct MetricSpec {
  std::string name;  // the results.csv column
  enum class Source {
    final_eval,   // the last greedy evaluation of training (train.eval): eval.<field>
    best_eval,    // the evaluation with the highest mean return: best_eval.<field>
    training,     // the training run itself: train.<field>
    last_update,  // the learner's last update: update.<field> (summary.json's last_update)
    evaluate,     // a greedy evaluation after training, with its own overrides
  } source = Source::final_eval;
  // final_eval / best_eval: mean_return, std_return, success_rate, mean_length.
  // training: steps, episodes, successful_episodes, wall_s, steps_per_s, and with
  //           train.stop_when threshold_reached, steps_to_threshold, time_to_threshold.
  // last_update: whatever the learner reports (dqn_continuous: loss, val_loss, ...); a
  //           field it does not report is an empty cell.
  // evaluate: mean_return, std_return, success_rate, mean_length, mean_final_error,
  //           mean_sq_final_error, rms_final_error, mean_steps_to_goal,
  //           mean_steps_to_goal_reached, mean_<control metric>
  //           (settling_time, overshoot, iae, ...).
  std::string field;
  // Source::evaluate only: episodes, the seed of their initial states, and --set style
  // overrides of the trained scenario (e.g. a fixed initial state).
  int episodes = 10;
  std::uint64_t eval_seed = 0;
  std::vector<std::string> overrides;
  // Measures wall-clock time (train.wall_s, steps_per_s, time_to_threshold): in timing.csv,
  // never in the deterministic results.csv.
  bool is_time() const {
    return source == Source::training &&
           (field == "wall_s" || field == "steps_per_s" || field == "time_to_threshold");
  }
};

struct GridSetting {
  std::vector<std::string> values;     // one YAML flow text per varied key ("[50, 50]", "0.97")
  std::vector<std::string> overrides;  // the grid's set: entries, then key=value per varied key
  Scenario scenario;                   // the base with those overrides, validated
};

struct Grid {
  std::string name, description;
  std::string source_file;            // the grid file
  std::string base_file;              // the base scenario, as resolved from the grid's directory
  std::vector<std::string> keys;      // varied keys: grid keys in written order, then zip keys
  std::vector<GridSetting> settings;  // cartesian order, the first axis slowest
  std::vector<std::uint64_t> seeds;
  std::vector<MetricSpec> metrics;
  std::vector<std::string> table_rows;                        // keys leading each table row
  std::vector<std::pair<std::string, std::string>> baseline;  // key -> value text
  // table.best: per setting, the trial with the highest (pick: max) or lowest (min) value of
  // the metric `best_by` ("best of k trainings", 001 Figs. 3.3, 3.5); empty = none.
  std::string best_by;
  bool best_lowest = false;
  // FNV-1a 64 of everything that determines the results (each setting's resolved scenario,
  // the seeds, the metrics), as 16 hex digits: an edited grid or base refuses --resume.
  std::string hash;

  std::size_t trial_count() const { return settings.size() * seeds.size(); }
};

// True when the YAML file is a grid (its top level has `base:`), not a scenario.
bool is_grid_file(const std::string& path);

// Loads and validates a grid and every setting's scenario. `overrides` (--set) apply to the
// base of every setting, before the varied keys. Throws ScenarioError (file:line:col: key).
Grid load_grid(const std::string& path, const std::vector<std::string>& overrides = {});

// The base scenario's text for its resolved path (the grid's folder / base:), or std::nullopt
// when there is no such file.
using GridBaseReader = std::function<std::optional<std::string>(const std::string& path)>;

// Same as load_grid, from the grid's text (the fuzz targets: no file is read); `path` is
// where the grid would be, for messages and for resolving base:.
Grid load_grid_text(const std::string& text, const std::string& path,
                    const GridBaseReader& read_base,
                    const std::vector<std::string>& overrides = {});

}  // namespace rlx
