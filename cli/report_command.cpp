#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "core/io/atomic_file.hpp"
#include "results/report/report_html.hpp"

namespace rlx::cli {

int run_report(const std::string& dir, const std::string& out) {
  const std::string target =
      out.empty() ? (std::filesystem::path(dir) / "report.html").string() : out;
  std::string html;
  try {
    html = build_report_html(dir);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  try {
    write_file_atomic(target, html);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  std::cout << target << "\n";
  return 0;
}

}  // namespace rlx::cli
