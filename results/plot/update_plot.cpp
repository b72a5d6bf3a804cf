#include "results/plot/update_plot.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "results/plot/learning_curves.hpp"
#include "results/table/csv.hpp"

namespace rlx {
namespace {

CurveSource update_source(const std::string& quantity) {
  CurveSource s;
  s.file = "updates.csv";
  s.x = "steps";
  s.y = quantity;
  s.x_label = "environment steps";
  s.y_label = quantity;
  return s;
}

std::string seed_name(const std::string& seed_dir) {
  return std::filesystem::path(seed_dir).filename().string();
}

}  // namespace

std::vector<std::string> update_quantities(const std::string& dir) {
  const auto curves = read_learning_curves(dir, update_source("update"));
  const std::string first =
      (std::filesystem::path(curves.front().seeds.front().seed_dir) / "updates.csv").string();
  std::vector<std::string> out;
  for (const auto& c : read_csv_file(first).header)
    if (c != "steps" && c != "update" && c != "n_updates") out.push_back(c);
  return out;
}

Figure update_figure(const std::string& dir, std::vector<std::string> quantities,
                     const std::string& title) {
  const std::vector<std::string> recorded = update_quantities(dir);
  if (quantities.empty()) quantities = recorded;
  if (quantities.empty())
    throw std::runtime_error("'" + dir +
                             "': updates.csv holds no update (the learner never updated: "
                             "raise train.steps)");
  for (const auto& q : quantities)
    if (std::find(recorded.begin(), recorded.end(), q) == recorded.end()) {
      std::string have;
      for (const auto& r : recorded) have += (have.empty() ? "" : ", ") + r;
      throw std::invalid_argument("--quantity '" + q +
                                  "': updates.csv has no such column; it has " + have);
    }
  Figure f;
  f.title = title;
  f.panel_height = 260;
  for (const auto& q : quantities) {
    PlotPanel panel;
    panel.title = q;
    panel.x_label = "environment steps";
    panel.y_label = q;
    for (const auto& curve : read_learning_curves(dir, update_source(q)))
      for (const auto& seed : curve.seeds) {
        PlotSeries s;
        s.label = (curve.label.empty() ? "" : curve.label + " ") + seed_name(seed.seed_dir);
        s.x = seed.steps;
        s.y = seed.returns;  // the quantity (SeedCurve names its y "returns")
        panel.series.push_back(std::move(s));
      }
    f.panels.push_back(std::move(panel));
  }
  return f;
}

}  // namespace rlx
