#include "results/report_html.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "results/csv_column.hpp"
#include "results/diff.hpp"
#include "results/html.hpp"
#include "results/learning_curves.hpp"
#include "results/statistics.hpp"
#include "results/table_plot.hpp"
#include "results/trajectory_plot.hpp"

namespace rlx {
namespace fs = std::filesystem;
namespace {

constexpr const char* kStyle =
    R"(body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#111}
h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}
table.data{border-collapse:collapse;font-size:.85em;margin:.5em 0}
table.data th,table.data td{border:1px solid #bbb;padding:.2em .5em;text-align:right}
table.data th{background:#eee}table.data td:first-child{text-align:left}
figure{margin:1em 0}img.plot{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:.85em;color:#444}pre{background:#f6f6f6;padding:.8em;overflow-x:auto;font-size:.8em}
details{margin:.4em 0}summary{cursor:pointer;font-weight:bold}.note{color:#555;font-size:.9em})";

const char* const kBandCaption =
    "Greedy evaluation return (evals.csv mean_return) against environment steps: the line is "
    "the mean over seeds, the band the 95 % confidence interval of that mean, "
    "mean -/+ t(0.975, n-1) s / sqrt(n) with s the sample standard deviation over the n seeds "
    "that evaluated at that step (no band where n = 1).";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + p.string() + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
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

std::string train_report(const fs::path& dir) {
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

std::string sweep_report(const fs::path& dir) {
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

}  // namespace

std::string build_report_html(const std::string& dir_text) {
  const fs::path dir(dir_text);
  if (!fs::is_directory(dir)) throw std::runtime_error("'" + dir_text + "': no such directory");
  const bool sweep = fs::is_directory(dir / "trials");
  const std::string title =
      "rlx report: " + fs::absolute(dir).lexically_normal().filename().string();
  const std::string body = sweep ? sweep_report(dir) : train_report(dir);
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         html_escape(title) + "</title>\n<style>\n" + kStyle + "\n</style>\n</head>\n<body>\n<h1>" +
         html_escape(title) + "</h1>\n" + body + "</body>\n</html>\n";
}

}  // namespace rlx
