#include "results/report/report_parts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/io/bounded_read.hpp"
#include "results/plot/plot_figure.hpp"
#include "results/plot/table_plot.hpp"
#include "results/plot/trajectory_plot.hpp"
#include "results/plot/update_plot.hpp"
#include "results/report/html.hpp"
#include "results/report/report_parts.hpp"
#include "results/table/csv_column.hpp"
#include "results/table/diff.hpp"
#include "results/table/statistics.hpp"

namespace rlx::report {
namespace {

const char* const kBandCaption =
    "Greedy evaluation return (evals.csv mean_return) against environment steps: the line is "
    "the mean over seeds, the band the 95 % confidence interval of that mean, "
    "mean -/+ t(0.975, n-1) s / sqrt(n) with s the sample standard deviation over the n seeds "
    "that evaluated at that step (no band where n = 1).";

}  // namespace

std::string read_text(const fs::path& p) {
  return read_file_bounded(p.string(), kMaxRunFileBytes, "run-file");
}

nlohmann::json read_json(const fs::path& p) {
  try {
    return nlohmann::json::parse(read_text(p));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(p.string() + ": " + e.what());
  }
}

std::string pre(const std::string& id, const std::string& text) {
  return "<pre id=\"" + html_escape(id) + "\">" + html_escape(text) + "</pre>\n";
}

std::string section(const std::string& id, const std::string& title, const std::string& body) {
  return "<section id=\"" + id + "\">\n<h2>" + html_escape(title) + "</h2>\n" + body +
         "</section>\n";
}

std::string cell_of(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "";
  return v.dump();
}

// summary.json as (dotted key, value) rows, nested objects flattened; the wall-clock
// fields (wall_s, steps_per_s, time_split_s) left out so the page is deterministic.
void flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::vector<std::string>>& rows) {
  for (const auto& [k, v] : j.items()) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (is_time_column(key)) continue;
    if (v.is_object())
      flatten(v, key, rows);
    else
      rows.push_back({key, cell_of(v)});
  }
}

std::string format_number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : ""; }

std::vector<fs::path> sorted_subdirs(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string curves_figure(const std::vector<LearningCurve>& curves, const std::string& title) {
  return html_png_figure("plot-curves",
                         render_figure(learning_curve_figure(curves, title), PlotFormat::png),
                         kBandCaption);
}

// Directories of simulate outputs: DIR/sim and every direct subdirectory with a metrics.csv.
std::vector<fs::path> simulate_dirs(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& d : sorted_subdirs(dir))
    if (d.filename() == "sim" || fs::exists(d / "metrics.csv")) out.push_back(d);
  return out;
}

// Element ids carry the directory name: "plot-trajectories-sim".
std::string simulate_section(const fs::path& sim, const std::string& scenario_file) {
  std::vector<TrajectoryFile> files;
  std::vector<fs::path> csvs;
  for (const auto& e : fs::directory_iterator(sim)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".csv" && name != "metrics.csv" && name != "units.csv")
      csvs.push_back(e.path());
  }
  std::sort(csvs.begin(), csvs.end());
  for (const auto& c : csvs) files.push_back({c.string(), c.stem().string()});
  std::string body;
  const std::string tag = sim.filename().string();
  if (fs::exists(sim / "metrics.csv"))
    body += "<h3>Control metrics</h3>\n" +
            html_table("table-metrics-" + tag, read_csv_file((sim / "metrics.csv").string()));
  if (!files.empty()) {
    TrajectoryPlotOptions opt;
    opt.title = sim.filename().string();
    opt.units = units_for(sim.string(), fs::exists(scenario_file) ? scenario_file : "");
    body += html_png_figure(
        "plot-trajectories-" + tag, render_figure(trajectory_figure(files, opt), PlotFormat::png),
        "States and inputs against time of " + std::to_string(files.size()) + " trajectories in " +
            sim.filename().string() + "/ (one panel per variable).");
  }
  return section(html_escape("simulate-" + tag), "Simulation: " + sim.filename().string() + "/",
                 body);
}

// Runs written before updates.csv existed get no section, a run without any update a note.
std::string updates_section(const fs::path& dir, const std::vector<fs::path>& seeds) {
  bool any_file = false, any_row = false;
  for (const auto& s : seeds)
    if (fs::exists(s / "updates.csv")) {
      any_file = true;
      any_row = any_row || !read_csv_file((s / "updates.csv").string()).rows.empty();
    }
  if (!any_file) return "";
  if (!any_row)
    return section("updates", "Learner diagnostics",
                   "<p class=\"note\">No update was made in any seed (updates.csv is empty): "
                   "the policy is its initialisation. Raise train.steps.</p>\n");
  const Figure f = update_figure(dir.string(), {}, "learner updates");
  return section("updates", "Learner diagnostics",
                 html_png_figure("plot-updates", render_figure(f, PlotFormat::png),
                                 "Each quantity the learner reported at its recorded updates "
                                 "(updates.csv; train.updates_every), one line per seed.") +
                     "<p class=\"note\">Plot it alone: <code>rlx plot updates DIR --out "
                     "updates.png</code>.</p>\n");
}

}  // namespace rlx::report
