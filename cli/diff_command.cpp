#include <spdlog/spdlog.h>

#include <iostream>

#include "cli/commands.hpp"
#include "results/table/diff.hpp"

namespace rlx::cli {

int run_diff(const std::string& a_path, const std::string& b_path, double rtol, double atol,
             const std::vector<std::string>& keys, const std::vector<std::string>& include) {
  std::vector<CellDifference> diffs;
  try {
    const CsvTable a = read_csv_file(a_path), b = read_csv_file(b_path);
    DiffOptions opt;
    opt.rtol = rtol;
    opt.atol = atol;
    opt.keys = keys;
    opt.include = include;
    diffs = diff_tables(a, b, opt);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  for (const auto& d : diffs)
    std::cout << d.row << ": " << d.column << ": " << a_path << " has '" << d.a << "', " << b_path
              << " has '" << d.b << "'\n";
  if (diffs.empty()) {
    std::cout << "no differences\n";
    return 0;
  }
  std::cout << diffs.size() << (diffs.size() == 1 ? " difference\n" : " differences\n");
  return 1;
}

}  // namespace rlx::cli
