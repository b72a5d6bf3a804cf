#pragma once
// The pieces rlx report's train and sweep pages share: files read as text or JSON, HTML
// sections, the learning-curve figure, simulate outputs. Internal to results/report/.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "results/plot/learning_curves.hpp"

namespace rlx::report {

namespace fs = std::filesystem;

// Throw std::runtime_error naming the file.
std::string read_text(const fs::path& p);
nlohmann::json read_json(const fs::path& p);

std::string pre(const std::string& id, const std::string& text);  // <pre id> with escaped text
std::string section(const std::string& id, const std::string& title, const std::string& body);
std::string cell_of(const nlohmann::json& v);  // a JSON value as a table cell
// summary.json as (dotted key, value) rows, nested objects flattened; the wall-clock
// fields (wall_s, steps_per_s, time_split_s) left out so the page is deterministic.
void flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::vector<std::string>>& rows);
std::string format_number(double v);  // 6 significant digits; "" for NaN
std::vector<fs::path> sorted_subdirs(const fs::path& dir);

// <figure id="plot-curves"> with the band's definition as caption.
std::string curves_figure(const std::vector<LearningCurve>& curves, const std::string& title);
// Directories of simulate outputs: DIR/sim and every direct subdirectory with a metrics.csv.
std::vector<fs::path> simulate_dirs(const fs::path& dir);
// Its metrics.csv as a table and its trajectories as a figure; units from its units.csv,
// else from `scenario_file` when that exists.
std::string simulate_section(const fs::path& sim, const std::string& scenario_file);
// "Learner diagnostics": the learner's own quantities per update (updates.csv) of the run or
// sweep in `dir`, one panel each, a line per seed (per setting and seed for a sweep); "" when
// no seed of `seed_dirs` has updates.csv (runs from before it existed).
std::string updates_section(const fs::path& dir, const std::vector<fs::path>& seed_dirs);

// The body of the page for a train run / a sweep directory.
std::string train_body(const fs::path& dir);
std::string sweep_body(const fs::path& dir);

}  // namespace rlx::report
