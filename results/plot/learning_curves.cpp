#include "results/plot/learning_curves.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "results/sweep/sweep_manifest.hpp"
#include "results/table/csv_column.hpp"
#include "results/table/statistics.hpp"

namespace rlx {
namespace fs = std::filesystem;
namespace {

// seed<k> subdirectories holding the source's file, in seed order (seed2 before seed10).
std::vector<fs::path> seed_dirs(const fs::path& dir, const CurveSource& src) {
  std::vector<std::pair<long, fs::path>> found;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!e.is_directory() || name.rfind("seed", 0) != 0 || name.size() == 4) continue;
    if (!std::all_of(name.begin() + 4, name.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    if (fs::exists(e.path() / src.file)) found.emplace_back(std::stol(name.substr(4)), e.path());
  }
  std::sort(found.begin(), found.end());
  std::vector<fs::path> out;
  for (auto& [k, p] : found) out.push_back(p);
  return out;
}

SeedCurve read_seed_curve(const fs::path& seed_dir, const CurveSource& src) {
  const std::string file = (seed_dir / src.file).string();
  const CsvTable t = read_csv_file(file);
  SeedCurve c;
  c.seed_dir = seed_dir.string();
  c.steps = column_numbers(t, column_index(t, src.x, file));
  c.returns = column_numbers(t, column_index(t, src.y, file));
  if (src.group.empty()) return c;
  const std::vector<double> group = column_numbers(t, column_index(t, src.group, file));
  double want = src.group_value;
  if (want < 0)
    for (double g : group)
      if (std::isfinite(g)) want = std::max(want, g);
  SeedCurve kept;
  kept.seed_dir = c.seed_dir;
  for (std::size_t i = 0; i < group.size(); ++i)
    if (group[i] == want) {
      kept.steps.push_back(c.steps[i]);
      kept.returns.push_back(c.returns[i]);
    }
  if (kept.steps.empty()) {
    std::string have;
    double last = -1;
    for (double g : group)
      if (g != last && std::isfinite(g)) {
        have += (have.empty() ? "" : ", ") + fmt::format("{}", g);
        last = g;
      }
    throw std::runtime_error(fmt::format("{}: no rows with {} = {} (recorded: {})", file, src.group,
                                         want, have.empty() ? "none" : have));
  }
  return kept;
}

LearningCurve read_curve(const fs::path& dir, const std::string& label, const CurveSource& src) {
  LearningCurve c;
  c.label = label;
  for (const auto& s : seed_dirs(dir, src)) c.seeds.push_back(read_seed_curve(s, src));
  c.points = curve_over_seeds(c.seeds);
  return c;
}

// Without sweep.json: "s003_lr=0.1_hidden=64-64" -> "lr=0.1_hidden=64-64".
std::string setting_label(const std::string& group) {
  const auto us = group.find('_');
  return group.size() > 1 && group[0] == 's' && us != std::string::npos ? group.substr(us + 1)
                                                                        : group;
}

// With sweep.json: "lr=0.1 hidden=[64, 64]", the last segment of each varied key and its
// value as the grid wrote it.
std::string setting_label(const SweepManifest& m, std::size_t setting) {
  std::string label;
  for (std::size_t k = 0; k < m.keys.size(); ++k) {
    const auto dot = m.keys[k].find_last_of('.');
    label += (k ? " " : "") + (dot == std::string::npos ? m.keys[k] : m.keys[k].substr(dot + 1)) +
             "=" + m.settings[setting][k];
  }
  return label;
}

}  // namespace

CurveSource fit_curve_source(const std::string& column, long fit) {
  if (column != "val_loss" && column != "loss")
    throw std::invalid_argument("--loss '" + column +
                                "': fit_curves.csv has 'val_loss' (held-out) and 'loss' "
                                "(training)");
  CurveSource s;
  s.file = "fit_curves.csv";
  s.x = "epoch";
  s.y = column;
  s.x_label = "epoch of the fit";
  s.y_label = column == "val_loss" ? "held-out loss (val_loss)" : "training loss";
  s.group = "train_step";
  s.group_value = fit < 0 ? -1.0 : static_cast<double>(fit);
  return s;
}

std::vector<CurvePoint> curve_over_seeds(const std::vector<SeedCurve>& seeds) {
  std::map<double, std::vector<double>> at_step;  // ordered by steps
  for (const auto& s : seeds)
    for (std::size_t i = 0; i < s.steps.size() && i < s.returns.size(); ++i)
      if (std::isfinite(s.steps[i]) && std::isfinite(s.returns[i]))
        at_step[s.steps[i]].push_back(s.returns[i]);
  std::vector<CurvePoint> points;
  for (const auto& [steps, values] : at_step) {
    CurvePoint p;
    p.steps = steps;
    p.n = static_cast<int>(values.size());
    p.mean = mean_of(values);
    const double half = values.size() >= 2 ? ci95_half_width(values) : 0.0;
    p.lo = p.mean - half;
    p.hi = p.mean + half;
    points.push_back(p);
  }
  return points;
}

std::vector<LearningCurve> read_learning_curves(const std::string& dir, const CurveSource& src) {
  const fs::path root(dir);
  if (!fs::is_directory(root)) throw std::runtime_error("'" + dir + "': no such directory");
  std::vector<LearningCurve> curves;
  if (fs::exists(root / "sweep.json")) {
    const SweepManifest m = read_manifest((root / "sweep.json").string());
    for (std::size_t i = 0; i < m.settings.size(); ++i) {
      const fs::path group = root / m.setting_dir(i);
      if (!fs::is_directory(group)) continue;  // another shard's setting
      LearningCurve c = read_curve(group, setting_label(m, i), src);
      if (!c.seeds.empty()) curves.push_back(std::move(c));
    }
  } else if (fs::is_directory(root / "trials")) {
    std::vector<fs::path> groups;
    for (const auto& e : fs::directory_iterator(root / "trials"))
      if (e.is_directory()) groups.push_back(e.path());
    std::sort(groups.begin(), groups.end());  // s001_ < s002_ ...: the grid's setting order
    for (const auto& g : groups) {
      LearningCurve c = read_curve(g, setting_label(g.filename().string()), src);
      if (!c.seeds.empty()) curves.push_back(std::move(c));
    }
  } else if (fs::exists(root / src.file)) {
    LearningCurve c;
    c.seeds.push_back(read_seed_curve(root, src));
    c.label = root.filename().string();
    c.points = curve_over_seeds(c.seeds);
    curves.push_back(std::move(c));
  } else {
    LearningCurve c = read_curve(root, "", src);
    if (!c.seeds.empty()) curves.push_back(std::move(c));
  }
  if (curves.empty())
    throw std::runtime_error("'" + dir + "': no " + src.file + " found (looked for DIR/" +
                             src.file + ", DIR/seed<k>/" + src.file + " and DIR/trials/*/seed<k>/" +
                             src.file + ")");
  return curves;
}

Figure learning_curve_figure(const std::vector<LearningCurve>& curves, const std::string& title,
                             const CurveSource& src) {
  PlotPanel panel;
  std::size_t most_seeds = 0;
  for (const auto& c : curves) most_seeds = std::max(most_seeds, c.seeds.size());
  panel.title =
      most_seeds > 1 ? "mean over seeds, 95 % confidence band (Student t)" : "one seed: no band";
  panel.x_label = src.x_label;
  panel.y_label = src.y_label;
  for (const auto& c : curves) {
    PlotSeries s;
    s.label = (c.label.empty() ? "mean" : c.label) + " (n=" + std::to_string(c.seeds.size()) + ")";
    for (const auto& p : c.points) {
      s.x.push_back(p.steps);
      s.y.push_back(p.mean);
      s.lo.push_back(p.lo);
      s.hi.push_back(p.hi);
    }
    panel.series.push_back(std::move(s));
  }
  Figure f;
  f.title = title;
  f.panels.push_back(std::move(panel));
  return f;
}

}  // namespace rlx
