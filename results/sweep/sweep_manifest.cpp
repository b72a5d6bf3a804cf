#include "results/sweep/sweep_manifest.hpp"

#include <fmt/format.h>

#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/io/bounded_read.hpp"

namespace rlx {

std::string SweepManifest::setting_dir(std::size_t setting) const {
  // Readable but safe on every file system: the last segment of each key and its value,
  // with brackets, spaces and commas folded to '-'.
  std::string slug;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string& key = keys[k];
    const auto dot = key.find_last_of('.');
    slug += (k ? "_" : "") + (dot == std::string::npos ? key : key.substr(dot + 1)) + "=";
    bool dash = false;
    for (char c : settings[setting][k]) {
      const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ||
                        c == '_' || c == '+';
      if (keep) {
        slug += c;
        dash = false;
      } else if (!dash && slug.back() != '=') {
        slug += '-';
        dash = true;
      }
    }
    while (slug.back() == '-') slug.pop_back();
  }
  if (slug.size() > 80) slug.resize(80);
  return fmt::format("trials/s{:03d}{}{}", setting, slug.empty() ? "" : "_", slug);
}

SweepManifest make_manifest(const Grid& g, int shard_index, int shard_count) {
  SweepManifest m;
  m.name = g.name;
  m.grid_file = g.source_file;
  m.hash = g.hash;
  m.keys = g.keys;
  for (const auto& s : g.settings) m.settings.push_back(s.values);
  m.seeds = g.seeds;
  for (const auto& metric : g.metrics) m.metrics.push_back({metric.name, metric.is_time()});
  m.table_rows = g.table_rows;
  for (const auto& k : g.keys)  // grid order, as read_manifest restores it
    for (const auto& [bk, bv] : g.baseline)
      if (bk == k) m.baseline.emplace_back(bk, bv);
  m.best_by = g.best_by;
  m.best_lowest = g.best_lowest;
  m.shard_index = shard_index;
  m.shard_count = shard_count;
  return m;
}

std::string manifest_json(const SweepManifest& m) {
  nlohmann::json j;
  j["rlx_version"] = RLX_VERSION;
  j["name"] = m.name;
  j["grid"] = m.grid_file;
  j["hash"] = m.hash;
  j["keys"] = m.keys;
  j["settings"] = m.settings;
  j["seeds"] = m.seeds;
  nlohmann::json metrics = nlohmann::json::array();
  for (const auto& x : m.metrics) metrics.push_back({{"name", x.name}, {"time", x.time}});
  j["metrics"] = metrics;
  nlohmann::json baseline = nlohmann::json::object();
  for (const auto& [k, v] : m.baseline) baseline[k] = v;
  j["table"] = {{"rows", m.table_rows}, {"baseline", baseline}};
  if (!m.best_by.empty())
    j["table"]["best"] = {{"by", m.best_by}, {"pick", m.best_lowest ? "min" : "max"}};
  j["shard"] = {{"index", m.shard_index}, {"count", m.shard_count}};
  return j.dump(2) + "\n";
}

SweepManifest read_manifest(const std::string& path) {
  if (!std::ifstream(path))
    throw std::runtime_error("cannot read '" + path + "': not a sweep directory");
  const std::string text = read_file_bounded(path, kMaxRunFileBytes, "run-file");
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    SweepManifest m;
    m.name = j.at("name").get<std::string>();
    m.grid_file = j.at("grid").get<std::string>();
    m.hash = j.at("hash").get<std::string>();
    m.keys = j.at("keys").get<std::vector<std::string>>();
    m.settings = j.at("settings").get<std::vector<std::vector<std::string>>>();
    m.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    for (const auto& x : j.at("metrics"))
      m.metrics.push_back({x.at("name").get<std::string>(), x.at("time").get<bool>()});
    m.table_rows = j.at("table").at("rows").get<std::vector<std::string>>();
    // Baseline keys in the order the grid names them (nlohmann's object sorts; the keys
    // list restores the grid order).
    const auto& b = j.at("table").at("baseline");
    for (const auto& k : m.keys)
      if (b.contains(k)) m.baseline.emplace_back(k, b.at(k).get<std::string>());
    if (j.at("table").contains("best")) {
      m.best_by = j["table"]["best"].at("by").get<std::string>();
      m.best_lowest = j["table"]["best"].at("pick").get<std::string>() == "min";
    }
    m.shard_index = j.at("shard").at("index").get<int>();
    m.shard_count = j.at("shard").at("count").get<int>();
    if (m.seeds.empty() || m.settings.empty()) throw std::runtime_error("no trials");
    // Every count later used as an index or divisor is checked here, once.
    for (std::size_t i = 0; i < m.settings.size(); ++i)
      if (m.settings[i].size() != m.keys.size())
        throw std::runtime_error(fmt::format("setting {} has {} values for {} keys", i,
                                             m.settings[i].size(), m.keys.size()));
    if (m.shard_count < 1 || m.shard_index < 1 || m.shard_index > m.shard_count)
      throw std::runtime_error(
          fmt::format("shard {}/{}: expected K/N with 1 <= K <= N", m.shard_index, m.shard_count));
    return m;
  } catch (const std::exception& e) {
    throw std::runtime_error("'" + path + "' is not a valid sweep manifest (" + e.what() + ")");
  }
}

}  // namespace rlx
