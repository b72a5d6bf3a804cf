// Grid YAML -> Grid, as strictly as scenarios are read: unknown keys, wrong types, unequal
// zip lists, unknown metrics and table keys are errors with file:line:col, and every
// setting's scenario is loaded and validated before anything runs. Format: docs/sweeps.md.
// This file reads the grid's own keys, its axes and seeds and builds the settings; the
// metrics: and table: sections are scenarios/grid_metrics_reader.cpp's.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "scenarios/grid.hpp"
#include "scenarios/grid_metrics_reader.hpp"
#include "scenarios/yaml_reader.hpp"

namespace rlx {
namespace {

using scenario_detail::check_evaluation_overrides;
using scenario_detail::check_stop_metrics;
using scenario_detail::contains;
using scenario_detail::Entry;
using scenario_detail::find_entry;
using scenario_detail::flow_text;
using scenario_detail::read_grid_metrics;
using scenario_detail::read_grid_table;
using scenario_detail::read_overrides;
using scenario_detail::Reader;

const std::vector<std::string> kGridKeys = {"name", "description", "base",    "set",  "grid",
                                            "zip",  "seeds",       "metrics", "table"};

// One axis of the product: keys varied together (one key for a grid entry, several for a
// zip group) and, per step along it, one value text per key.
struct Axis {
  std::vector<std::string> keys;
  std::vector<YAML::Node> key_nodes;             // where each key was written (for errors)
  std::vector<std::vector<std::string>> values;  // values[i][k]
  std::vector<YAML::Node> nodes;                 // where step i was written (for errors)
};

std::vector<YAML::Node> value_list(Reader& r, const Entry& e) {
  if (!e.value.IsSequence() || e.value.size() == 0)
    r.fail(e.value, e.path, "is " + scenario_detail::describe(e.value),
           "a non-empty list of values, e.g. [0.9, 0.99]");
  return r.elements(e.value, e.path);
}

Axis read_grid_axis(Reader& r, const Entry& e) {
  Axis a;
  a.keys = {e.key};
  a.key_nodes = {e.key_node};
  for (const auto& v : value_list(r, e)) {
    a.values.push_back({flow_text(v)});
    a.nodes.push_back(v);
  }
  return a;
}

Axis read_zip_group(Reader& r, const YAML::Node& group, const std::string& path) {
  r.require_map(group, path);
  Axis a;
  std::size_t len = 0;
  for (const auto& e : r.named_entries(group, path)) {
    const auto vs = value_list(r, e);
    if (a.keys.empty()) {
      len = vs.size();
      a.values.resize(len);
      a.nodes = vs;
    } else if (vs.size() != len) {
      r.fail(e.value, e.path,
             fmt::format("has {} values but '{}' has {}", vs.size(), a.keys.front(), len),
             "lists of equal length in one zip group (they are varied together)");
    }
    a.keys.push_back(e.key);
    a.key_nodes.push_back(e.key_node);
    for (std::size_t i = 0; i < len; ++i) a.values[i].push_back(flow_text(vs[i]));
  }
  if (a.keys.empty()) r.fail(group, path, "is an empty zip group", "key: [values] entries");
  return a;
}

std::vector<std::uint64_t> read_seeds(Reader& r, const Entry& e) {
  std::vector<std::uint64_t> seeds;
  if (e.value.IsScalar()) {
    const int n = r.integer(e.value, e.path, 1);
    if (static_cast<std::size_t>(n) > scenario_detail::kMaxSeeds)
      r.fail(e.value, e.path, fmt::format("{} seeds are too many", n),
             fmt::format("at most {} seeds", scenario_detail::kMaxSeeds));
    for (int i = 0; i < n; ++i) seeds.push_back(static_cast<std::uint64_t>(i));
    return seeds;
  }
  if (!e.value.IsSequence() || e.value.size() == 0)
    r.fail(e.value, e.path, "is " + scenario_detail::describe(e.value),
           "a count (seeds: 5 means 0..4) or a non-empty list of seeds");
  if (e.value.size() > scenario_detail::kMaxSeeds)
    r.fail(e.value, e.path, fmt::format("lists {} seeds", e.value.size()),
           fmt::format("at most {} seeds", scenario_detail::kMaxSeeds));
  const auto els = r.elements(e.value, e.path);
  std::set<std::uint64_t> seen;  // a set: a long list is checked in n log n, not n^2
  for (std::size_t i = 0; i < els.size(); ++i) {
    const auto s =
        static_cast<std::uint64_t>(r.integer(els[i], scenario_detail::index_path(e.path, i), 0));
    if (!seen.insert(s).second)
      r.fail(els[i], scenario_detail::index_path(e.path, i),
             fmt::format("seed {} is listed twice", s), "distinct seeds");
    seeds.push_back(s);
  }
  return seeds;
}

// The grid's own keys: name, description and the base scenario (resolved from the grid's
// folder).
std::string read_header(Reader& r, const std::string& path, const YAML::Node& root,
                        const std::vector<Entry>& es, const GridBaseReader& read_base, Grid& g) {
  if (const Entry* e = find_entry(es, "name")) g.name = r.text(e->value, e->path);
  if (const Entry* e = find_entry(es, "description")) g.description = r.text(e->value, e->path);
  const Entry* base = find_entry(es, "base");
  if (!base) r.fail(root, "", "missing required key 'base'", "base: the scenario file to vary");
  const std::filesystem::path base_rel = r.text(base->value, base->path);
  g.base_file = (std::filesystem::path(path).parent_path() / base_rel).lexically_normal().string();
  std::optional<std::string> base_text = read_base(g.base_file);
  if (!base_text)
    r.fail(base->value, base->path, "no such file '" + g.base_file + "'",
           "a scenario path relative to the grid file's folder");
  if (g.name.empty()) g.name = std::filesystem::path(path).stem().string();
  return std::move(*base_text);
}

// The axes of grid: then zip:, their keys into g.keys (each key varied once, and not also
// fixed by set: or --set).
std::vector<Axis> read_axes(Reader& r, const std::string& path, const std::vector<Entry>& es,
                            const std::vector<std::string>& fixed, Grid& g) {
  std::vector<Axis> axes;
  if (const Entry* e = find_entry(es, "grid"))
    for (const auto& a : r.named_entries(e->value, e->path)) axes.push_back(read_grid_axis(r, a));
  if (const Entry* e = find_entry(es, "zip")) {
    const auto groups = r.elements(e->value, e->path);
    for (std::size_t i = 0; i < groups.size(); ++i)
      axes.push_back(read_zip_group(r, groups[i], scenario_detail::index_path(e->path, i)));
  }
  for (const auto& a : axes)
    for (const auto& k : a.keys) {
      if (contains(g.keys, k))
        throw ScenarioError(path + ": '" + k +
                            "' is varied twice (in grid: and a zip group, or two groups); "
                            "expected each key once");
      g.keys.push_back(k);
    }
  for (const auto& f : fixed) {
    const std::string key = f.substr(0, f.find('='));
    if (contains(g.keys, key))
      throw ScenarioError(path + ": --set " + key +
                          ": the grid varies this key; expected a key the grid does not vary");
  }
  return axes;
}

// seeds: and metrics: (both required); a metric must not share a name with a results.csv
// column.
const Entry* read_seeds_and_metrics(Reader& r, const YAML::Node& root, const std::vector<Entry>& es,
                                    Grid& g) {
  const Entry* seeds = find_entry(es, "seeds");
  if (!seeds) r.fail(root, "", "missing required key 'seeds'", "seeds: 5 or seeds: [0, 1, 2]");
  g.seeds = read_seeds(r, *seeds);
  const Entry* metrics = find_entry(es, "metrics");
  if (!metrics)
    r.fail(root, "", "missing required key 'metrics'", "metrics: [eval.mean_return, ...]");
  g.metrics = read_grid_metrics(r, *metrics);
  // results.csv and timing.csv hold these columns beside the metrics.
  for (const auto& m : g.metrics)
    if (contains({"trial", "seed", "status", "wall_s", "trials", "failed"}, m.name) ||
        contains(g.keys, m.name))
      r.fail(metrics->value, metrics->path,
             "metric name '" + m.name + "' is also a column of results.csv",
             "a name other than trial, seed, status, wall_s, trials, failed and the varied keys");
  return metrics;
}

// Whether the loader's message `what` says that `key` (its last part) is unknown: "unknown
// key 'learning_rat'", "unknown q_learning hyperparameter 'learning_rat'".
bool unknown_key_error(const std::string& what, const std::string& key) {
  const auto dot = key.find_last_of('.');
  const std::string leaf = dot == std::string::npos ? key : key.substr(dot + 1);
  const auto at = what.find("unknown ");
  return at != std::string::npos && what.find("'" + leaf + "'", at) != std::string::npos;
}

// Setting `i` of the cartesian product, the first axis slowest (like nested loops in written
// order), with its scenario loaded and validated.
GridSetting load_setting(Reader& r, const std::string& path, const Grid& g,
                         const std::string& base_text, const std::vector<Axis>& axes,
                         const std::vector<std::string>& fixed, std::size_t i) {
  GridSetting s;
  s.overrides = fixed;
  std::size_t rest = i;
  std::vector<std::size_t> step(axes.size());
  for (std::size_t a = axes.size(); a-- > 0;) {
    step[a] = rest % axes[a].values.size();
    rest /= axes[a].values.size();
  }
  std::string label;
  for (std::size_t a = 0; a < axes.size(); ++a)
    for (std::size_t k = 0; k < axes[a].keys.size(); ++k) {
      const std::string& v = axes[a].values[step[a]][k];
      s.values.push_back(v);
      s.overrides.push_back(axes[a].keys[k] + "=" + v);
      label += (label.empty() ? "" : ", ") + axes[a].keys[k] + " = " + v;
    }
  try {
    s.scenario = load_scenario_text(base_text, g.base_file, s.overrides);
  } catch (const ScenarioError& e) {
    // Point at the grid value the scenario loader blamed ("--set KEY: ..."), or at its key
    // when the key itself is unknown (a typo), else at the first varied value of the setting.
    const std::string what = e.what();
    std::string where = path;
    for (std::size_t a = 0; a < axes.size(); ++a)
      for (std::size_t k = 0; k < axes[a].keys.size(); ++k)
        if (where == path && what.find("--set " + axes[a].keys[k]) != std::string::npos)
          where = r.locate(unknown_key_error(what, axes[a].keys[k]) ? axes[a].key_nodes[k]
                                                                    : axes[a].nodes[step[a]],
                           "");
    if (where == path && !axes.empty()) where = r.locate(axes[0].nodes[step[0]], "");
    const std::string what_text = e.what();
    // Name the base file when the loader's message does not (an override that cannot apply).
    const std::string base =
        what_text.find(g.base_file) == std::string::npos ? " of base " + g.base_file : "";
    throw ScenarioError(where + ": setting " + (label.empty() ? "(base)" : label) + base + ": " +
                        what_text);
  }
  s.scenario.train.seeds = {0};  // a trial trains one seed; the grid lists them
  return s;
}

// Every setting must have a baseline to compare with: the setting with the baseline's
// values on its keys and the same values elsewhere.
void check_baselines(Reader& r, const Grid& g, const std::vector<Entry>& es) {
  if (g.baseline.empty()) return;
  std::set<std::vector<std::string>> present;  // n log n: grids of 10^4 settings stay fast
  for (const auto& s : g.settings) present.insert(s.values);
  for (const auto& s : g.settings) {
    std::vector<std::string> want = s.values;
    for (std::size_t k = 0; k < g.keys.size(); ++k)
      for (const auto& [bk, bv] : g.baseline)
        if (bk == g.keys[k]) want[k] = bv;
    if (!present.count(want)) {
      std::string listed;
      for (const auto& [bk, bv] : g.baseline)
        listed += (listed.empty() ? "" : ", ") + bk + " = " + bv;
      const Entry* table = find_entry(es, "table");
      r.fail(table->value, table->path, "baseline " + listed + " is not a setting of the grid",
             "values listed under grid: or zip: for those keys");
    }
  }
}

// FNV-1a 64: small, stable across platforms and library versions (unlike std::hash).
std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", h);
}

// What a grid's results depend on: every setting's resolved scenario, the seeds and the
// metric definitions.
std::string grid_hash(const Grid& g) {
  std::string hashed = "rlx-grid-v1\n";
  for (const auto& s : g.settings) hashed += scenario_to_yaml(s.scenario) + "\n";
  for (auto seed : g.seeds) hashed += fmt::format("seed {}\n", seed);
  for (const auto& m : g.metrics) {
    hashed += fmt::format("metric {} {} {} {} {}", m.name, static_cast<int>(m.source), m.field,
                          m.episodes, m.eval_seed);
    for (const auto& o : m.overrides) hashed += " " + o;
    hashed += "\n";
  }
  return fnv1a_hex(hashed);
}

}  // namespace

bool is_grid_file(const std::string& path) {
  try {
    // Bounded read (a /dev/zero "grid" must not grow memory); any error: not a grid.
    const YAML::Node root = YAML::Load(scenario_detail::read_text_file(path));
    return root.IsMap() && root["base"];
  } catch (const std::exception&) {  // YAML errors, or reading a directory: not a grid
    return false;
  }
}

Grid load_grid(const std::string& path, const std::vector<std::string>& overrides) {
  const GridBaseReader read_base = [](const std::string& base) -> std::optional<std::string> {
    if (!std::filesystem::exists(base)) return std::nullopt;
    return scenario_detail::read_text_file(base);
  };
  return load_grid_text(scenario_detail::read_text_file(path), path, read_base, overrides);
}

Grid load_grid_text(const std::string& text, const std::string& path,
                    const GridBaseReader& read_base, const std::vector<std::string>& overrides) {
  const YAML::Node root = scenario_detail::parse_yaml(text, path);
  Grid g;
  g.source_file = path;
  std::map<std::string, SourceLocation> locations;
  Reader r(path, {}, locations);
  if (!root.IsMap())
    r.fail(root, "", "the grid is " + scenario_detail::describe(root),
           "a mapping with base:, grid: and metrics:");
  const auto es = r.entries(root, "", kGridKeys);
  const std::string base_text = read_header(r, path, root, es, read_base, g);

  std::vector<std::string> fixed;
  if (const Entry* e = find_entry(es, "set")) fixed = read_overrides(r, *e);
  fixed.insert(fixed.end(), overrides.begin(), overrides.end());
  const std::vector<Axis> axes = read_axes(r, path, es, fixed, g);
  const Entry* metrics = read_seeds_and_metrics(r, root, es, g);

  std::size_t total = 1;
  for (const auto& a : axes) {
    total *= a.values.size();  // each axis has >= 1 value; stop before it can overflow
    if (total > scenario_detail::kMaxGridSettings)
      r.fail(root, "grid",
             fmt::format("has more than {} settings (the product of the value lists)",
                         scenario_detail::kMaxGridSettings),
             "a grid of at most that many settings (split it into several grids)");
  }
  if (total * g.seeds.size() > scenario_detail::kMaxSweepTrials)
    r.fail(root, "seeds",
           fmt::format("{} settings x {} seeds are {} trials", total, g.seeds.size(),
                       total * g.seeds.size()),
           fmt::format("at most {} trials in one sweep", scenario_detail::kMaxSweepTrials));
  // The base file was read once, by read_header (a grid of 10^4 settings re-read it 10^4
  // times before), and a large grid says how far it got.
  for (std::size_t i = 0; i < total; ++i) {
    if (total >= 2000 && i > 0 && i % 1000 == 0)
      spdlog::info("{}: loaded {} of {} settings", path, i, total);
    g.settings.push_back(load_setting(r, path, g, base_text, axes, fixed, i));
  }
  // After the settings: a typo in a grid key is reported at that key, not at the table's
  // baseline or rows that name the key correctly (and so "not a varied key").
  if (const Entry* e = find_entry(es, "table")) read_grid_table(r, *e, g);
  check_baselines(r, g, es);
  check_evaluation_overrides(r, g, *metrics);
  check_stop_metrics(r, g, *metrics);
  g.hash = grid_hash(g);
  return g;
}

}  // namespace rlx
