#include "results/table/diff.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

namespace rlx {
namespace {

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec == std::errc() && ptr == end) return true;
  if (s == "nan" || s == "NaN") {
    v = std::nan("");
    return true;
  }
  return false;
}

bool numbers_match(double x, double y, const DiffOptions& opt) {
  if (std::isnan(x) || std::isnan(y)) return std::isnan(x) && std::isnan(y);
  if (x == y) return true;  // also equal infinities
  return std::abs(x - y) <= opt.atol + opt.rtol * std::max(std::abs(x), std::abs(y));
}

int column_of(const CsvTable& t, const std::string& name) {
  const auto it = std::find(t.header.begin(), t.header.end(), name);
  return it == t.header.end() ? -1 : static_cast<int>(it - t.header.begin());
}

}  // namespace

bool is_time_column(const std::string& name) {
  const auto has = [&](const char* s) { return name.find(s) != std::string::npos; };
  return has("wall") || has("time") ||
         (name.size() >= 5 && name.compare(name.size() - 5, 5, "per_s") == 0);
}

std::vector<CellDifference> diff_tables(const CsvTable& a, const CsvTable& b,
                                        const DiffOptions& opt) {
  std::vector<int> key_a, key_b;
  for (const auto& k : opt.keys) {
    key_a.push_back(column_of(a, k));
    key_b.push_back(column_of(b, k));
    if (key_a.back() < 0 || key_b.back() < 0)
      throw std::invalid_argument("key column '" + k + "' is missing from " +
                                  (key_a.back() < 0 ? "the first" : "the second") + " table");
  }
  auto key_of = [&](const std::vector<std::string>& row, const std::vector<int>& cols,
                    std::size_t index) {
    if (cols.empty()) return "row " + std::to_string(index + 1);
    std::string k;
    for (std::size_t i = 0; i < cols.size(); ++i)
      k += (i ? "," : "") + opt.keys[i] + "=" + row[static_cast<std::size_t>(cols[i])];
    return k;
  };
  std::map<std::string, std::size_t> rows_b;
  for (std::size_t i = 0; i < b.rows.size(); ++i) rows_b[key_of(b.rows[i], key_b, i)] = i;

  std::vector<CellDifference> out;
  const auto compared = [&](const std::string& col) {
    return !is_time_column(col) ||
           std::find(opt.include.begin(), opt.include.end(), col) != opt.include.end() ||
           std::find(opt.keys.begin(), opt.keys.end(), col) != opt.keys.end();
  };
  for (const auto& col : a.header)
    if (compared(col) && column_of(b, col) < 0)
      out.push_back({"header", col, "present", "missing"});
  for (const auto& col : b.header)
    if (compared(col) && column_of(a, col) < 0)
      out.push_back({"header", col, "missing", "present"});

  std::map<std::string, bool> seen;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const std::string key = key_of(a.rows[i], key_a, i);
    const auto it = rows_b.find(key);
    if (it == rows_b.end()) {
      out.push_back({key, "(row)", "present", "missing"});
      continue;
    }
    seen[key] = true;
    const auto& rb = b.rows[it->second];
    for (std::size_t c = 0; c < a.header.size(); ++c) {
      const std::string& col = a.header[c];
      const int cb = column_of(b, col);
      if (cb < 0 || !compared(col)) continue;
      const std::string& va = a.rows[i][c];
      const std::string& vb = rb[static_cast<std::size_t>(cb)];
      double x, y;
      const bool equal =
          (parse_number(va, x) && parse_number(vb, y)) ? numbers_match(x, y, opt) : va == vb;
      if (!equal) out.push_back({key, col, va, vb});
    }
  }
  for (std::size_t i = 0; i < b.rows.size(); ++i) {
    const std::string key = key_of(b.rows[i], key_b, i);
    if (!seen.count(key)) out.push_back({key, "(row)", "missing", "present"});
  }
  return out;
}

}  // namespace rlx
