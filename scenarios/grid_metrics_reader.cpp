#include "scenarios/grid_metrics_reader.hpp"

#include <yaml-cpp/yaml.h>

namespace rlx::scenario_detail {
namespace {

const std::vector<std::string> kEvalFields = {"mean_return", "std_return", "success_rate",
                                              "mean_length"};

const std::vector<std::string> kTrainFields = {
    "steps",  "episodes",    "successful_episodes", "first_success_episode", "streak10_episode",
    "wall_s", "steps_per_s", "threshold_reached",   "steps_to_threshold",    "time_to_threshold"};

// The train.stop_when fields: a grid that asks for them needs the rule in every setting.
const std::vector<std::string> kStopFields = {"threshold_reached", "steps_to_threshold",
                                              "time_to_threshold"};

// The evaluation's own fields, then mean_<control metric> (core/control/control_metrics.hpp).
const std::vector<std::string> kEvaluateFields = [] {
  std::vector<std::string> f{"mean_return",     "std_return",         "success_rate",
                             "mean_length",     "mean_final_error",   "mean_sq_final_error",
                             "rms_final_error", "mean_steps_to_goal", "mean_steps_to_goal_reached"};
  for (const auto& name : ControlMetrics::names()) f.push_back("mean_" + name);
  return f;
}();

// "eval.mean_return", "best_eval.success_rate", "train.wall_s", "update.val_loss".
MetricSpec read_metric_name(Reader& r, const YAML::Node& n, const std::string& path) {
  const std::string t = r.text(n, path);
  MetricSpec m;
  m.name = t;
  const auto dot = t.find('.');
  const std::string group = dot == std::string::npos ? t : t.substr(0, dot);
  const std::string field = dot == std::string::npos ? "" : t.substr(dot + 1);
  std::vector<std::string> all;
  for (const auto& f : kEvalFields) all.push_back("eval." + f);
  for (const auto& f : kEvalFields) all.push_back("best_eval." + f);
  for (const auto& f : kTrainFields) all.push_back("train." + f);
  const std::vector<std::string>* fields = nullptr;
  if (group == "eval") {
    m.source = MetricSpec::Source::final_eval;
    fields = &kEvalFields;
  } else if (group == "best_eval") {
    m.source = MetricSpec::Source::best_eval;
    fields = &kEvalFields;
  } else if (group == "train") {
    m.source = MetricSpec::Source::training;
    fields = &kTrainFields;
  } else if (group == "update" && is_identifier(field)) {
    // The learner's own update metrics (summary.json's last_update), e.g. update.val_loss:
    // the names depend on the learner, so any identifier is taken.
    m.source = MetricSpec::Source::last_update;
    m.field = field;
    return m;
  }
  all.push_back("update.<learner metric>");
  if (!fields || !contains(*fields, field))
    r.fail_unknown(n, path, "unknown metric", t, all,
                   ", or {name: ..., evaluate: {...}, value: ...}");
  m.field = field;
  return m;
}

// {name: start_return, evaluate: {episodes: 1, seed: 0, set: {...}}, value: mean_return}
MetricSpec read_metric_map(Reader& r, const YAML::Node& n, const std::string& path) {
  const auto es = r.entries(n, path, {"name", "evaluate", "value"});
  MetricSpec m;
  m.source = MetricSpec::Source::evaluate;
  const Entry* name = find_entry(es, "name");
  if (!name) r.fail(n, path, "missing required key 'name'", "name: the results.csv column");
  m.name = r.text(name->value, name->path);
  const Entry* value = find_entry(es, "value");
  if (!value)
    r.fail(n, path, "missing required key 'value'", "value: one of " + join_names(kEvaluateFields));
  m.field = r.text(value->value, value->path);
  if (!contains(kEvaluateFields, m.field))
    r.fail_unknown(value->value, value->path, "unknown evaluation value", m.field, kEvaluateFields);
  if (const Entry* ev = find_entry(es, "evaluate")) {
    for (const auto& e : r.entries(ev->value, ev->path, {"episodes", "seed", "set"})) {
      if (e.key == "episodes") m.episodes = r.integer(e.value, e.path, 1);
      if (e.key == "seed") m.eval_seed = static_cast<std::uint64_t>(r.integer(e.value, e.path, 0));
      if (e.key == "set") m.overrides = read_overrides(r, e);
    }
  }
  return m;
}

}  // namespace

std::string flow_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

std::vector<std::string> read_overrides(Reader& r, const Entry& e) {
  std::vector<std::string> out;
  for (const auto& kv : r.named_entries(e.value, e.path))
    out.push_back(kv.key + "=" + flow_text(kv.value));
  return out;
}

std::vector<MetricSpec> read_grid_metrics(Reader& r, const Entry& e) {
  std::vector<MetricSpec> out;
  const auto els =
      e.value.IsScalar() ? std::vector<YAML::Node>{e.value} : r.elements(e.value, e.path);
  for (std::size_t i = 0; i < els.size(); ++i) {
    const std::string path = e.value.IsScalar() ? e.path : scenario_detail::index_path(e.path, i);
    MetricSpec m =
        els[i].IsMap() ? read_metric_map(r, els[i], path) : read_metric_name(r, els[i], path);
    for (const auto& prev : out)
      if (prev.name == m.name)
        r.fail(els[i], path, "metric '" + m.name + "' is listed twice", "distinct metric names");
    out.push_back(std::move(m));
  }
  if (out.empty()) r.fail(e.value, e.path, "lists no metric", "at least one metric");
  return out;
}

// best: {by: eval.mean_return, pick: max}: `by` names one of the grid's metrics.
void read_best(Reader& r, const Entry& t, Grid& g) {
  const auto es = r.entries(t.value, t.path, {"by", "pick"});
  const Entry* by = find_entry(es, "by");
  if (!by) r.fail(t.value, t.path, "missing required key 'by'", "best: {by: METRIC, pick: max}");
  g.best_by = r.text(by->value, by->path);
  std::vector<std::string> names;
  for (const auto& m : g.metrics) names.push_back(m.name);
  if (!contains(names, g.best_by))
    r.fail_unknown(by->value, by->path, "is not a metric of the grid:", g.best_by, names);
  if (const Entry* pick = find_entry(es, "pick")) {
    const std::string p = r.text(pick->value, pick->path);
    if (p != "max" && p != "min")
      r.fail_unknown(pick->value, pick->path, "unknown pick", p, {"max", "min"});
    g.best_lowest = p == "min";
  }
}

void read_grid_table(Reader& r, const Entry& e, Grid& g) {
  for (const auto& t : r.entries(e.value, e.path, {"rows", "baseline", "best"})) {
    if (t.key == "best") {
      read_best(r, t, g);
    } else if (t.key == "rows") {
      const auto els =
          t.value.IsScalar() ? std::vector<YAML::Node>{t.value} : r.elements(t.value, t.path);
      for (const auto& k : els) {
        const std::string key = r.text(k, t.path);
        if (!contains(g.keys, key)) r.fail_unknown(k, t.path, "is not a varied key:", key, g.keys);
        g.table_rows.push_back(key);
      }
    } else {
      for (const auto& b : r.named_entries(t.value, t.path)) {
        if (!contains(g.keys, b.key))
          r.fail_unknown(b.key_node, b.path, "is not a varied key:", b.key, g.keys);
        g.baseline.emplace_back(b.key, flow_text(b.value));
      }
    }
  }
}

void check_stop_metrics(const Reader& r, const Grid& g, const Entry& metrics) {
  for (const auto& m : g.metrics) {
    if (m.source != MetricSpec::Source::training || !contains(kStopFields, m.field)) continue;
    for (const auto& s : g.settings)
      if (!s.scenario.train.stop_when.active())
        r.fail(metrics.value, metrics.path,
               "metric '" + m.name + "' needs train.stop_when, which a setting lacks",
               "train.stop_when: {metric: mean_return, at_least: ...} in the base or set:");
  }
}

void check_evaluation_overrides(const Reader& r, const Grid& g, const Entry& metrics) {
  for (const auto& m : g.metrics) {
    if (m.overrides.empty()) continue;
    try {
      load_scenario_text(scenario_to_yaml(g.settings.front().scenario), g.base_file, m.overrides);
    } catch (const ScenarioError& e) {
      throw ScenarioError(r.locate(metrics.value, metrics.path) + ": metrics: " + m.name +
                          ": evaluate.set: " + e.what());
    }
  }
}

}  // namespace rlx::scenario_detail
