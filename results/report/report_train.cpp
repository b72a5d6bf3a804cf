// rlx report for a train run: results per seed, the curve, simulate outputs, the scenario.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

std::string train_body(const fs::path& dir) {
  const std::vector<LearningCurve> curves = read_learning_curves(dir.string());
  const LearningCurve& run = curves.front();
  std::vector<fs::path> seeds;
  for (const auto& s : run.seeds) seeds.emplace_back(s.seed_dir);

  // Per-seed results from summary.json (a seed without one: training did not finish).
  std::vector<std::vector<std::string>> rows;
  std::vector<double> finals, bests;
  std::string scenario_name, learner;
  for (const auto& s : seeds) {
    const std::string seed = s.filename().string();
    if (!fs::exists(s / "summary.json")) {
      rows.push_back({seed, "no summary.json", "", "", "", "", ""});
      continue;
    }
    const nlohmann::json j = read_json(s / "summary.json");
    scenario_name = j.value("scenario", scenario_name);
    learner = j.value("learner", learner);
    const auto field = [&](const char* a, const char* b) {
      return j.contains(a) && j[a].contains(b) ? cell_of(j[a][b]) : std::string();
    };
    rows.push_back({seed, j.value("status", ""), cell_of(j.value("steps", nlohmann::json())),
                    cell_of(j.value("episodes", nlohmann::json())),
                    field("final_eval", "mean_return"), field("best_eval", "mean_return"),
                    field("best_eval", "steps")});
    finals.push_back(cell_number(rows.back()[4]));
    bests.push_back(cell_number(rows.back()[5]));
  }
  const auto mean_ci = [](const std::vector<double>& v) {
    if (v.empty()) return std::string();
    return v.size() < 2 ? format_number(mean_of(v))
                        : format_number(mean_of(v)) + " ± " + format_number(ci95_half_width(v));
  };
  rows.push_back({"mean ± ci95", "", "", "", mean_ci(finals), mean_ci(bests), ""});

  std::string html = "<p>Train run of scenario <b>" + html_escape(scenario_name) +
                     "</b>, learner <b>" + html_escape(learner) + "</b>, " +
                     std::to_string(seeds.size()) + " seed(s).</p>\n";
  html += section("results", "Results per seed",
                  html_table("table-seeds",
                             {"seed", "status", "steps", "episodes", "final eval return",
                              "best eval return", "best at steps"},
                             rows) +
                      "<p class=\"note\">ci95: half-width of the 95 % Student-t interval of "
                      "the mean over seeds.</p>\n");
  html += section("curves", "Learning curve", curves_figure(curves, scenario_name));
  html += updates_section(dir, seeds);
  const fs::path config = seeds.front() / "config.yaml";
  for (const auto& sim : simulate_dirs(dir)) html += simulate_section(sim, config.string());
  if (fs::exists(config))
    html += section("scenario",
                    "Resolved scenario (" + seeds.front().filename().string() + "/config.yaml)",
                    pre("scenario-yaml", read_text(config)));
  std::string details;
  for (const auto& s : seeds) {
    const std::string seed = s.filename().string();
    details += "<details id=\"details-" + seed + "\"><summary>" + seed + "</summary>\n";
    if (fs::exists(s / "summary.json")) {
      std::vector<std::vector<std::string>> summary;
      flatten(read_json(s / "summary.json"), "", summary);
      details += html_table("table-summary-" + seed, {"summary.json", "value"}, summary);
    }
    details += html_table("table-evals-" + seed, read_csv_file((s / "evals.csv").string()));
    details += "</details>\n";
  }
  html += section("seeds", "Per-seed details", details);
  return html;
}

}  // namespace rlx::report
