#include "core/learn/update_log.hpp"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rlx {
namespace {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

}  // namespace

void UpdateLog::add(long step, long update, const LearnerMetrics& metrics) {
  Row row{step, update, std::vector<double>(columns_.size(), kMissing)};
  for (const auto& [name, v] : metrics.values) {
    const auto it = std::find(columns_.begin(), columns_.end(), name);
    if (it == columns_.end()) {
      columns_.push_back(name);
      row.values.push_back(v);
    } else {
      row.values[static_cast<std::size_t>(it - columns_.begin())] = v;
    }
  }
  rows_.push_back(std::move(row));
}

double UpdateLog::value(const Row& row, std::size_t c) const {
  return c < row.values.size() ? row.values[c] : kMissing;
}

void UpdateLog::save(TensorStore& out, const std::string& prefix) const {
  const std::size_t w = 2 + columns_.size();
  std::vector<double> table;
  table.reserve(rows_.size() * w);
  for (const Row& r : rows_) {
    table.push_back(static_cast<double>(r.step));
    table.push_back(static_cast<double>(r.update));
    for (std::size_t c = 0; c < columns_.size(); ++c) table.push_back(value(r, c));
  }
  out.put_f64(prefix + ".rows", table.data(),
              {static_cast<std::int64_t>(rows_.size()), static_cast<std::int64_t>(w)});
  std::string names;
  for (const auto& c : columns_) names += c + "\n";
  out.metadata()["rlx." + prefix + ".columns"] = names;
}

void UpdateLog::load(const TensorStore& in, const std::string& prefix) {
  columns_.clear();
  rows_.clear();
  if (!in.has(prefix + ".rows")) return;
  const auto meta = in.metadata().find("rlx." + prefix + ".columns");
  if (meta == in.metadata().end())
    throw std::runtime_error(prefix + ".rows has no column names (rlx." + prefix + ".columns)");
  std::istringstream names(meta->second);
  for (std::string line; std::getline(names, line);) columns_.push_back(line);
  const auto& t = in.at(prefix + ".rows");
  const std::size_t w = 2 + columns_.size();
  if (t.shape.size() != 2 || t.shape[1] != static_cast<std::int64_t>(w) || t.shape[0] < 0)
    throw std::runtime_error(prefix + ".rows must be rows x " + std::to_string(w) +
                             " (step, update and one column per name)");
  std::vector<double> table(static_cast<std::size_t>(t.shape[0]) * w);
  in.get_f64(prefix + ".rows", table.data(), table.size());
  for (std::size_t k = 0; k + w <= table.size(); k += w)
    rows_.push_back({static_cast<long>(table[k]), static_cast<long>(table[k + 1]),
                     std::vector<double>(table.begin() + static_cast<std::ptrdiff_t>(k + 2),
                                         table.begin() + static_cast<std::ptrdiff_t>(k + w))});
}

}  // namespace rlx
