#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "results/plot/learning_curves.hpp"
#include "results/plot/plot_output.hpp"
#include "results/plot/table_plot.hpp"
#include "results/plot/trajectory_plot.hpp"
#include "results/plot/update_plot.hpp"
#include "results/table/csv.hpp"

namespace rlx::cli {
namespace {

// Renders, writes, prints the paths; every failure before the write is bad input (exit 2).
template <class BuildFigure>
int plot(const std::string& out, BuildFigure build) {
  try {
    (void)plot_targets(out);  // an unknown extension fails before any reading
    for (const auto& path : write_figure(build(), out)) std::cout << path << "\n";
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

}  // namespace

int run_plot_curves(const std::string& dir, const std::string& out, const std::string& title) {
  return plot(out, [&] {
    std::filesystem::path named = std::filesystem::absolute(dir).lexically_normal();
    if (named.filename().empty()) named = named.parent_path();  // "runs/x/"
    return learning_curve_figure(read_learning_curves(dir),
                                 title.empty() ? named.filename().string() : title);
  });
}

int run_plot_updates(const std::string& dir, const std::vector<std::string>& quantities,
                     const std::string& out, const std::string& title) {
  return plot(out, [&] {
    std::filesystem::path named = std::filesystem::absolute(dir).lexically_normal();
    if (named.filename().empty()) named = named.parent_path();
    return update_figure(dir, quantities,
                         title.empty() ? named.filename().string() + ": learner updates" : title);
  });
}

int run_plot_fit(const std::string& dir, const std::string& loss, long fit, const std::string& out,
                 const std::string& title) {
  return plot(out, [&] {
    const CurveSource src = fit_curve_source(loss, fit);
    std::filesystem::path named = std::filesystem::absolute(dir).lexically_normal();
    if (named.filename().empty()) named = named.parent_path();
    const std::string which = fit < 0 ? "last recorded fit" : "fit " + std::to_string(fit);
    return learning_curve_figure(
        read_learning_curves(dir, src),
        title.empty() ? named.filename().string() + ": " + loss + ", " + which : title, src);
  });
}

int run_plot_trajectory(const std::vector<std::string>& files,
                        const std::vector<std::string>& labels,
                        const std::vector<std::string>& vars, const std::string& scenario,
                        const std::string& out, const std::string& title) {
  return plot(out, [&] {
    if (!labels.empty() && labels.size() != files.size())
      throw std::invalid_argument("--label given " + std::to_string(labels.size()) + " times for " +
                                  std::to_string(files.size()) +
                                  " files; give one per file or none");
    std::vector<TrajectoryFile> inputs;
    for (std::size_t i = 0; i < files.size(); ++i)
      inputs.push_back(
          {files[i], labels.empty() ? std::filesystem::path(files[i]).stem().string() : labels[i]});
    TrajectoryPlotOptions opt;
    opt.vars = vars;
    opt.title = title;
    opt.units = units_for(std::filesystem::path(files.at(0)).parent_path().string(), scenario);
    return trajectory_figure(inputs, opt);
  });
}

int run_plot_table(const std::string& file, const std::string& metric, const std::string& out,
                   const std::string& title) {
  return plot(out, [&] {
    const CsvTable table = read_csv_file(file);
    return table_figure(table, file, metric, title.empty() ? metric : title);
  });
}

}  // namespace rlx::cli
