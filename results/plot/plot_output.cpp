#include "results/plot/plot_output.hpp"

#include <filesystem>

#include "core/io/atomic_file.hpp"

namespace rlx {
namespace fs = std::filesystem;

std::vector<std::pair<std::string, PlotFormat>> plot_targets(const std::string& out) {
  if (fs::path(out).extension().empty())
    return {{out + ".svg", PlotFormat::svg}, {out + ".png", PlotFormat::png}};
  return {{out, plot_format_of(out)}};
}

std::vector<std::string> write_figure(const Figure& figure, const std::string& out) {
  const auto targets = plot_targets(out);
  std::vector<std::string> bytes;
  for (const auto& [path, format] : targets) bytes.push_back(render_figure(figure, format));
  std::vector<std::string> written;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const fs::path parent = fs::path(targets[i].first).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
    write_file_atomic(targets[i].first, bytes[i]);
    written.push_back(targets[i].first);
  }
  return written;
}

}  // namespace rlx
