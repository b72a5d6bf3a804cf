// Scenario YAML -> typed structs, strictly: every mapping's keys are checked, every value's
// type and range, every name against the registries and the chosen plant. The reference of
// the format is docs/scenario-format.md; keep the two in step.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/config_error.hpp"
#include "core/random/distribution.hpp"
#include "plants/registry.hpp"
#include "scenarios/learner_reader.hpp"
#include "scenarios/metrics_reader.hpp"
#include "scenarios/plant_reader.hpp"
#include "scenarios/reward_reader.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/section_keys.hpp"
#include "scenarios/yaml_overrides.hpp"
#include "scenarios/yaml_reader.hpp"

namespace rlx {
namespace {

using scenario_detail::child_path;
using scenario_detail::contains;
using scenario_detail::Entry;
using scenario_detail::find_entry;
using scenario_detail::index_path;
using scenario_detail::is_identifier;
using scenario_detail::join_names;
using scenario_detail::kEnvKeys;
using scenario_detail::read_learner;
using scenario_detail::read_plant;
using scenario_detail::read_reward;
using scenario_detail::read_train;
using scenario_detail::Reader;

std::vector<std::string> names_of(const std::vector<Quantity>& qs) {
  std::vector<std::string> out;
  for (const auto& q : qs) out.push_back(q.name);
  return out;
}

// ------------------------------------------------------------------------------------ env

// Names already bound in the env's variable table: a goal or define must not reuse one.
struct TakenNames {
  std::vector<std::pair<std::string, std::string>> names;  // name -> what it is
  explicit TakenNames(const PlantInfo& info) {
    for (const auto& s : info.states) names.emplace_back(s.name, "a state of " + info.name);
    for (const auto& y : info.outputs) names.emplace_back(y.name, "an output of " + info.name);
    for (const auto& u : info.inputs) names.emplace_back(u.name, "an input of " + info.name);
    for (const auto& p : info.params) names.emplace_back(p.name, "a parameter of " + info.name);
    // Bound by the env itself (core/env/env.cpp) and by the formula language.
    names.emplace_back("t", "the episode time");
    names.emplace_back("step", "the step counter");
    names.emplace_back("pi", "a constant");
  }
  const std::string* find(const std::string& n) const {
    for (const auto& [name, what] : names)
      if (name == n) return &what;
    return nullptr;
  }
};

void check_new_name(Reader& r, const Entry& e, TakenNames& taken, const std::string& what) {
  if (!is_identifier(e.key))
    r.fail(e.key_node, e.path, "'" + e.key + "' is not a valid variable name",
           "letters, digits and _, starting with a letter or _");
  if (e.key.rfind("prev_", 0) == 0)
    r.fail(e.key_node, e.path, "'" + e.key + "' uses the reserved prefix prev_",
           "a name not starting with prev_ (the env binds prev_<name> to previous values)");
  if (const std::string* other = taken.find(e.key))
    r.fail(e.key_node, e.path, "'" + e.key + "' is already " + *other,
           "a " + what + " name different from every state, input and parameter");
  taken.names.emplace_back(e.key, "defined in " + e.path.substr(0, e.path.rfind('.')));
}

Distribution read_distribution(Reader& r, const YAML::Node& n, const std::string& path) {
  const std::string text = r.formula(n, path);
  try {
    return parse_distribution(text);
  } catch (const std::invalid_argument& ex) {
    const std::string msg = ex.what();
    const bool says_expected = msg.find("expected") != std::string::npos;
    r.fail(n, path, msg,
           says_expected ? "" : "a number, uniform(a, b), normal(mu, sigma) or choice(v1, ...)");
  }
}

const std::string& read_state_name(Reader& r, const YAML::Node& n, const std::string& path,
                                   const PlantInfo& info, std::string& out) {
  out = r.text(n, path);
  const auto states = names_of(info.states);
  if (!contains(states, out))
    r.fail_unknown(n, path, "unknown " + info.name + " state", out, states);
  return out;
}

// The required `type` of the map n (a sensor or a disturbance, `what`), one of `types`; `hint`
// lists them when it is missing.
std::string read_type(Reader& r, const YAML::Node& n, const std::string& path, const char* what,
                      const std::vector<std::string>& types, const char* hint) {
  r.require_map(n, path);
  const auto all = r.named_entries(n, path);
  const Entry* type = find_entry(all, "type");
  if (!type) r.fail(n, path, "missing required key 'type'", hint);
  std::string t = r.text(type->value, type->path);
  if (!contains(types, t))
    r.fail_unknown(type->value, type->path, std::string("unknown ") + what + " type", t, types);
  return t;
}

SensorConfig read_sensor(Reader& r, const YAML::Node& n, const std::string& path,
                         const PlantInfo& info) {
  SensorConfig sc;
  sc.type = read_type(r, n, path, "sensor", {"drop", "encoder", "freeze", "gaussian"},
                      "type: gaussian, encoder, drop or freeze");
  std::vector<std::string> allowed;
  if (sc.type == "gaussian") {
    allowed = {"type", "variable", "sigma"};
  } else if (sc.type == "encoder") {
    allowed = {"type", "variable", "resolution", "velocity"};
  } else if (sc.type == "drop") {
    allowed = {"type", "variable", "probability"};
  } else if (sc.type == "freeze") {
    allowed = {"type", "variable", "from", "until"};
  }
  const auto es = r.entries(n, path, allowed);
  for (const auto& required : allowed)
    if (required != "velocity" && !find_entry(es, required))
      r.fail(n, path, "missing required key '" + required + "' of a " + sc.type + " sensor",
             "keys " + join_names(allowed));
  for (const auto& e : es) {
    if (e.key == "variable") read_state_name(r, e.value, e.path, info, sc.variable);
    if (e.key == "sigma") sc.sigma = r.number_in(e.value, e.path, 0.0, kInf);
    if (e.key == "resolution") sc.resolution = r.number_in(e.value, e.path, 0.0, kInf, true);
    if (e.key == "probability") sc.probability = r.number_in(e.value, e.path, 0.0, 1.0);
    if (e.key == "from") sc.from = r.number_in(e.value, e.path, 0.0, kInf);
    if (e.key == "until") sc.until = r.number_in(e.value, e.path, 0.0, kInf);
    if (e.key == "velocity") {
      read_state_name(r, e.value, e.path, info, sc.velocity);
      if (sc.velocity == sc.variable)
        r.fail(e.value, e.path, "the velocity is the measured position itself",
               "another state, which receives the differentiated quantised position");
    }
  }
  if (sc.type == "freeze" && sc.until < sc.from) {
    const Entry* until = find_entry(es, "until");
    r.fail(until->value, until->path,
           fmt::format("the window ends ({} s) before it starts ({} s)", sc.until, sc.from),
           "until >= from");
  }
  return sc;
}

// One breakpoint of a stepwise input disturbance: [time, value].
std::pair<double, double> read_breakpoint(Reader& r, const YAML::Node& n, const std::string& path) {
  const std::vector<double> tv = r.numbers(n, path);
  if (tv.size() != 2)
    r.fail(n, path, fmt::format("{} values", tv.size()), "a pair [time in s, value]");
  if (!(tv[0] >= 0))
    r.fail(n[0], index_path(path, 0), fmt::format("the time {} is negative", tv[0]),
           "a time >= 0 [s]");
  return {tv[0], tv[1]};
}

DisturbanceConfig read_disturbance(Reader& r, const YAML::Node& n, const std::string& path,
                                   const PlantInfo& info) {
  DisturbanceConfig dc;
  dc.type = read_type(r, n, path, "disturbance", {"impulse", "input"}, "type: impulse or input");
  std::vector<std::string> allowed, required;
  if (dc.type == "impulse") {
    allowed = {"type", "variable", "at", "value"};
    required = allowed;
  } else if (dc.type == "input") {
    allowed = {"type", "input", "value", "steps"};
    required = {"type", "input"};
  }
  const auto es = r.entries(n, path, allowed);
  for (const auto& key : required)
    if (!find_entry(es, key))
      r.fail(n, path, "missing required key '" + key + "' of an " + dc.type + " disturbance",
             "keys " + join_names(allowed));
  if (dc.type == "input" &&
      (find_entry(es, "value") != nullptr) == (find_entry(es, "steps") != nullptr))
    r.fail(n, path, "an input disturbance needs exactly one of 'value' and 'steps'",
           "value: a constant (or distribution) or steps: [[time, value], ...]");
  const auto inputs = names_of(info.inputs);
  for (const auto& e : es) {
    if (e.key == "variable") read_state_name(r, e.value, e.path, info, dc.variable);
    if (e.key == "at") dc.at = r.number_in(e.value, e.path, 0.0, kInf);
    if (e.key == "value") dc.value = read_distribution(r, e.value, e.path);
    if (e.key == "input") {
      dc.input = r.text(e.value, e.path);
      if (!contains(inputs, dc.input))
        r.fail_unknown(e.value, e.path, "unknown " + info.name + " input", dc.input, inputs);
    }
    if (e.key == "steps") {
      const auto items = r.elements(e.value, e.path);
      if (items.empty())
        r.fail(e.value, e.path, "no breakpoints", "a list of [time in s, value] pairs");
      for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string ip = index_path(e.path, i);
        dc.steps.push_back(read_breakpoint(r, items[i], ip));
        if (i > 0 && !(dc.steps[i].first > dc.steps[i - 1].first))
          r.fail(items[i], ip,
                 fmt::format("the time {} does not follow {}", dc.steps[i].first,
                             dc.steps[i - 1].first),
                 "breakpoint times in increasing order");
      }
    }
  }
  return dc;
}

void read_env(Reader& r, const Entry& section, const PlantInfo& info, EnvConfig& env) {
  TakenNames taken(info);
  const auto states = names_of(info.states);
  for (const auto& e : r.entries(section.value, section.path, kEnvKeys)) {
    if (e.key == "max_steps") {
      env.max_steps = r.integer(e.value, e.path, 1);
    } else if (e.key == "init") {
      env.init.clear();
      for (const auto& ie : r.named_entries(e.value, e.path)) {
        if (!contains(states, ie.key))
          r.fail_unknown(ie.key_node, ie.path, "unknown " + info.name + " state", ie.key, states);
        env.init.emplace_back(ie.key, read_distribution(r, ie.value, ie.path));
      }
    } else if (e.key == "goals") {
      env.goals.clear();
      for (const auto& ge : r.named_entries(e.value, e.path)) {
        check_new_name(r, ge, taken, "goal");
        env.goals.emplace_back(ge.key, read_distribution(r, ge.value, ge.path));
      }
    } else if (e.key == "define") {
      env.define.clear();
      for (const auto& de : r.named_entries(e.value, e.path)) {
        check_new_name(r, de, taken, "defined variable");
        env.define.emplace_back(de.key, r.formula(de.value, de.path));
      }
    } else if (e.key == "observe") {
      env.observe.clear();
      const auto items = r.elements(e.value, e.path);
      for (std::size_t i = 0; i < items.size(); ++i)
        env.observe.push_back(r.formula(items[i], index_path(e.path, i)));
    } else if (e.key == "terminate_if") {
      env.terminate_if.clear();
      if (e.value.IsSequence()) {
        const auto items = r.elements(e.value, e.path);
        for (std::size_t i = 0; i < items.size(); ++i)
          env.terminate_if.push_back(r.formula(items[i], index_path(e.path, i)));
      } else if (!e.value.IsNull()) {
        env.terminate_if.push_back(r.formula(e.value, e.path));
      }
    } else if (e.key == "success_if") {
      // Empty (or `success_if: ""`) means no success criterion.
      env.success_if =
          e.value.IsNull() || r.text(e.value, e.path).empty() ? "" : r.formula(e.value, e.path);
    } else if (e.key == "error") {
      env.error =
          e.value.IsNull() || r.text(e.value, e.path).empty() ? "" : r.formula(e.value, e.path);
    } else if (e.key == "normalize_actions") {
      env.normalize_actions = r.boolean(e.value, e.path);
    } else if (e.key == "actions") {
      // [[-10], [10]] or, for a single-input plant, [-10, 10].
      env.actions.clear();
      const auto items = r.elements(e.value, e.path);
      for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string path = index_path(e.path, i);
        std::vector<double> a = items[i].IsSequence()
                                    ? r.numbers(items[i], path)
                                    : std::vector<double>{r.number(items[i], path)};
        if (a.size() != info.inputs.size())
          r.fail(items[i], path,
                 fmt::format("{} values for {} inputs", a.size(), info.inputs.size()),
                 "one value per input (" + join_names(names_of(info.inputs)) + ")");
        env.actions.push_back(std::move(a));
      }
    } else if (e.key == "sensors") {
      env.sensors.clear();
      const auto items = r.elements(e.value, e.path);
      for (std::size_t i = 0; i < items.size(); ++i)
        env.sensors.push_back(read_sensor(r, items[i], index_path(e.path, i), info));
    } else {
      env.disturbances.clear();
      const auto items = r.elements(e.value, e.path);
      for (std::size_t i = 0; i < items.size(); ++i)
        env.disturbances.push_back(read_disturbance(r, items[i], index_path(e.path, i), info));
    }
  }
}

// -------------------------------------------------------------------------------- control

// A PD entry without `rate:` has no derivative term; "0" is a formula the env can compile.
const std::string kNoRate = "0";

void read_control(Reader& r, const Entry& section, const PlantInfo& info, ControlConfig& cc) {
  const auto states = names_of(info.states);
  const auto inputs = names_of(info.inputs);
  for (const auto& e : r.entries(section.value, section.path, {"lqr", "pd"})) {
    if (e.key == "lqr") {
      for (const auto& le : r.entries(e.value, e.path, {"q", "r", "goal", "sampled"})) {
        if (le.key == "sampled") {
          cc.lqr.sampled = r.boolean(le.value, le.path);
          continue;
        }
        if (le.key == "goal") {
          cc.lqr.goal.clear();
          for (const auto& ge : r.named_entries(le.value, le.path)) {
            if (!contains(states, ge.key))
              r.fail_unknown(ge.key_node, ge.path, "unknown " + info.name + " state", ge.key,
                             states);
            cc.lqr.goal.emplace_back(ge.key, r.number(ge.value, ge.path));
          }
          continue;
        }
        const bool is_q = le.key == "q";
        const std::vector<std::string>& channels = is_q ? states : inputs;
        std::vector<double> diag = r.numbers(le.value, le.path);
        if (!diag.empty() && diag.size() != channels.size())
          r.fail(le.value, le.path,
                 fmt::format("{} values for {} {}", diag.size(), channels.size(),
                             is_q ? "states" : "inputs"),
                 "one weight per " + std::string(is_q ? "state" : "input") + " (" +
                     join_names(channels) + ")");
        for (std::size_t i = 0; i < diag.size(); ++i) {
          const bool ok = is_q ? diag[i] >= 0 : diag[i] > 0;
          if (!ok)
            r.fail(le.value[i], index_path(le.path, i), fmt::format("{} is out of range", diag[i]),
                   is_q ? "a weight >= 0 (Q must be positive semi-definite)"
                        : "a weight > 0 (R must be positive definite)");
        }
        (is_q ? cc.lqr.q : cc.lqr.r) = diag;
      }
    } else {
      cc.pd.clear();
      const auto items = r.elements(e.value, e.path);
      for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string path = index_path(e.path, i);
        const auto pes = r.entries(items[i], path, {"input", "error", "rate", "kp", "kd"});
        if (!find_entry(pes, "error"))
          r.fail(items[i], path, "missing required key 'error'",
                 "error: the formula to drive to zero, e.g. theta");
        PdConfig pd;
        if (!inputs.empty()) pd.input = inputs.front();
        pd.rate = kNoRate;
        for (const auto& pe : pes) {
          if (pe.key == "input") {
            pd.input = r.text(pe.value, pe.path);
            if (!contains(inputs, pd.input))
              r.fail_unknown(pe.value, pe.path, "unknown " + info.name + " input", pd.input,
                             inputs);
          }
          if (pe.key == "error") pd.error = r.formula(pe.value, pe.path);
          if (pe.key == "rate") pd.rate = r.formula(pe.value, pe.path);
          if (pe.key == "kp") pd.kp = r.number(pe.value, pe.path);
          if (pe.key == "kd") pd.kd = r.number(pe.value, pe.path);
        }
        cc.pd.push_back(pd);
      }
    }
  }
}

// ----------------------------------------------------------------------------------- root

const std::vector<std::string> kTopKeys = {"name",    "description", "plant", "env",    "reward",
                                           "control", "learner",     "train", "metrics"};

Scenario read_scenario(const YAML::Node& root, const std::string& file,
                       const std::vector<std::string>& override_paths) {
  Scenario s;
  s.source_file = file;
  Reader r(file, override_paths, s.locations);
  if (!root.IsDefined() || root.IsNull())
    throw ScenarioError(file +
                        ": the scenario is empty; expected a mapping with at least "
                        "name: and plant: {type: ...}");
  if (!root.IsMap())
    r.fail(root, "", "the scenario is " + scenario_detail::describe(root),
           "a mapping with at least name: and plant: {type: ...}");
  const auto es = r.named_entries(root, "");
  for (const auto& e : es) {
    if (!contains(kTopKeys, e.key))
      r.fail_unknown(e.key_node, e.path, "unknown key", e.key, kTopKeys);
  }
  const Entry* name = find_entry(es, "name");
  if (!name) r.fail(root, "", "missing required key 'name'", "name: a short scenario name");
  s.name = r.text(name->value, name->path);
  if (const Entry* d = find_entry(es, "description")) s.description = r.text(d->value, d->path);

  const Entry* plant = find_entry(es, "plant");
  if (!plant) r.fail(root, "", "missing required key 'plant'", "plant: {type: ...}");
  const PlantInfo& info = read_plant(r, *plant, s.plant);
  if (const Entry* env = find_entry(es, "env")) read_env(r, *env, info, s.env);
  if (const Entry* reward = find_entry(es, "reward"))
    if (!reward->value.IsNull()) s.reward = read_reward(r, reward->value, reward->path);
  if (const Entry* control = find_entry(es, "control")) read_control(r, *control, info, s.control);
  if (const Entry* learner = find_entry(es, "learner")) read_learner(r, *learner, s.learner);
  if (const Entry* train = find_entry(es, "train")) read_train(r, *train, s.train);
  if (s.train.stop_when.metric == "success_rate" && s.env.success_if.empty())
    throw ScenarioError(s.where("train.stop_when.metric") +
                        ": train.stop_when.metric: success_rate needs env.success_if; expected "
                        "mean_return, or an env.success_if formula");
  if (const Entry* metrics = find_entry(es, "metrics")) read_metrics(r, *metrics, s.metrics);
  return s;
}

}  // namespace

std::string Scenario::where(const std::string& key) const {
  std::string k = key;
  while (!k.empty()) {
    if (const auto it = locations.find(k); it != locations.end()) {
      const SourceLocation& l = it->second;
      if (l.line <= 0) return l.file;
      return fmt::format("{}:{}:{}", l.file, l.line, l.column);
    }
    const auto cut = k.find_last_of(".[");
    if (cut == std::string::npos) break;
    k.resize(cut);
  }
  return source_file;
}

Scenario load_scenario_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides) {
  YAML::Node root = scenario_detail::parse_yaml(text, name);
  if (!overrides.empty() && (!root.IsDefined() || root.IsNull()))
    root.reset(YAML::Node(YAML::NodeType::Map));
  const auto paths = scenario_detail::apply_overrides(root, overrides);
  return read_scenario(root, name, paths);
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  return load_scenario_text(scenario_detail::read_text_file(path), path, overrides);
}

}  // namespace rlx
