// Scenario structs -> YAML that re-loads to equal structs (the config.yaml of a run).
// Doubles are written in their shortest round-trip form (fmt "{}"), which the loader reads
// back with the correctly rounded std::from_chars, so every value survives bit for bit.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "plants/registry.hpp"
#include "scenarios/scenario.hpp"

namespace rlx {
namespace {

std::string num(double v) { return fmt::format("{}", v); }

const PlantInfo* find_info(const std::string& type) {
  for (const auto& p : plant_registry())
    if (p.info().name == type) return &p.info();
  return nullptr;
}

std::string distribution_text(const Distribution& d) {
  if (!d.text.empty()) return d.text;
  std::vector<std::string> args;
  for (double a : d.args) args.push_back(num(a));
  const std::string joined = fmt::format("{}", fmt::join(args, ", "));
  switch (d.kind) {
    case Distribution::Kind::constant:
      return joined;
    case Distribution::Kind::uniform:
      return "uniform(" + joined + ")";
    case Distribution::Kind::normal:
      return "normal(" + joined + ")";
    case Distribution::Kind::choice:
      return "choice(" + joined + ")";
  }
  return joined;
}

void numbers(YAML::Emitter& out, const std::vector<double>& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double x : v) out << num(x);
  out << YAML::EndSeq;
}

// Formulas go in block lists: in a flow list [a, b] a comma inside max(a, b) would split it.
void texts(YAML::Emitter& out, const std::vector<std::string>& v) {
  if (v.empty()) out << YAML::Flow;
  out << YAML::BeginSeq;
  for (const auto& t : v) out << t;
  out << YAML::EndSeq;
}

template <class Pairs, class F>
void named(YAML::Emitter& out, const Pairs& pairs, F value) {
  if (pairs.empty()) out << YAML::Flow;
  out << YAML::BeginMap;
  for (const auto& [k, v] : pairs) out << YAML::Key << k << YAML::Value << value(v);
  out << YAML::EndMap;
}

void plant_params(YAML::Emitter& out, const PlantConfig& p, const PlantInfo* info) {
  out << YAML::Key << "params" << YAML::Value;
  if (p.params.empty()) out << YAML::Flow;
  out << YAML::BeginMap;
  // The values are the schema's text (numbers already in shortest round-trip form); booleans
  // are written as YAML booleans.
  for (const auto& [name, value] : p.params) {
    bool boolean = false;
    if (info)
      for (const auto& o : info->params)
        boolean = boolean || (o.name == name && o.kind == OptionKind::boolean);
    out << YAML::Key << name << YAML::Value;
    if (boolean) {
      out << parse_boolean_text(value);
    } else {
      out << value;
    }
  }
  out << YAML::EndMap;
}

// A state or input of an ode plant, in flow style.
void ode_quantity(YAML::Emitter& out, const OdeQuantitySpec& q) {
  out << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << q.name;
  out << YAML::Key << "unit" << YAML::Value << q.unit;
  out << YAML::Key << "range" << YAML::Value << YAML::Flow << YAML::BeginSeq << q.lo << q.hi
      << YAML::EndSeq;
  out << YAML::Key << "default" << YAML::Value << num(q.initial);
  out << YAML::Key << "doc" << YAML::Value << q.doc;
  out << YAML::EndMap;
}

std::string bound(double v) { return std::isinf(v) ? (v < 0 ? "-inf" : "inf") : num(v); }

// The ode plant as written: the parameters' values are the resolved ones (p.params).
void ode_plant(YAML::Emitter& out, const PlantConfig& p) {
  const OdePlantSpec& spec = *p.ode;
  out << YAML::Key << "summary" << YAML::Value << spec.summary;
  for (const auto* list : {&spec.states, &spec.inputs}) {
    out << YAML::Key << (list == &spec.states ? "states" : "inputs") << YAML::Value;
    if (list->empty()) out << YAML::Flow;
    out << YAML::BeginSeq;
    for (const auto& q : *list) ode_quantity(out, q);
    out << YAML::EndSeq;
  }
  out << YAML::Key << "params" << YAML::Value;
  if (spec.params.empty()) out << YAML::Flow;
  out << YAML::BeginMap;
  for (const auto& param : spec.params) {
    std::string value = num(param.value);
    for (const auto& [name, text] : p.params)
      if (name == param.name) value = text;
    out << YAML::Key << param.name << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "value" << YAML::Value << value;
    out << YAML::Key << "unit" << YAML::Value << param.unit;
    out << YAML::Key << "range" << YAML::Value << YAML::Flow << YAML::BeginSeq << bound(param.lo)
        << bound(param.hi) << YAML::EndSeq;
    out << YAML::Key << "doc" << YAML::Value << param.doc;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  // Formulas in block style: a comma inside max(a, b) would split a flow mapping.
  out << YAML::Key << "derivatives" << YAML::Value << YAML::BeginMap;
  for (const auto& d : spec.derivatives) out << YAML::Key << d.name << YAML::Value << d.formula;
  out << YAML::EndMap;
  out << YAML::Key << "outputs" << YAML::Value;
  if (spec.outputs.empty()) out << YAML::Flow;
  out << YAML::BeginMap;
  for (const auto& y : spec.outputs) {
    out << YAML::Key << y.name << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "formula" << YAML::Value << y.formula;
    out << YAML::Key << "unit" << YAML::Value << y.unit;
    out << YAML::Key << "doc" << YAML::Value << y.doc;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

void plant(YAML::Emitter& out, const PlantConfig& p) {
  const PlantInfo* info = find_info(p.type);
  out << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << p.type;
  if (p.ode) {
    ode_plant(out, p);
  } else if (p.mujoco) {
    out << YAML::Key << "model" << YAML::Value << p.mujoco->model;
    out << YAML::Key << "bodies" << YAML::Value;
    texts(out, p.mujoco->bodies);
  } else {
    plant_params(out, p, info);
  }
  const IntegratorConfig& ic = p.integrator;
  out << YAML::Key << "integrator" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "method" << YAML::Value << ic.method;
  out << YAML::Key << "rtol" << YAML::Value << num(ic.rtol);
  out << YAML::Key << "atol" << YAML::Value << num(ic.atol);
  out << YAML::Key << "substeps" << YAML::Value << ic.substeps;
  out << YAML::Key << "max_step" << YAML::Value << num(ic.max_step);
  out << YAML::EndMap;
  out << YAML::Key << "dt" << YAML::Value << num(p.dt);
  out << YAML::EndMap;
}

void disturbance(YAML::Emitter& out, const DisturbanceConfig& d) {
  out << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << d.type;
  if (d.type == "impulse") {
    out << YAML::Key << "variable" << YAML::Value << d.variable;
    out << YAML::Key << "at" << YAML::Value << num(d.at);
  } else {
    out << YAML::Key << "input" << YAML::Value << d.input;
  }
  if (d.steps.empty()) {
    out << YAML::Key << "value" << YAML::Value << distribution_text(d.value);
  } else {
    out << YAML::Key << "steps" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& [t, v] : d.steps) numbers(out, {t, v});
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

void env(YAML::Emitter& out, const EnvConfig& e) {
  auto dist = [](const Distribution& d) { return distribution_text(d); };
  auto same = [](const std::string& s) { return s; };
  out << YAML::BeginMap;
  out << YAML::Key << "max_steps" << YAML::Value << e.max_steps;
  out << YAML::Key << "init" << YAML::Value;
  named(out, e.init, dist);
  out << YAML::Key << "goals" << YAML::Value;
  named(out, e.goals, dist);
  out << YAML::Key << "define" << YAML::Value;
  named(out, e.define, same);
  out << YAML::Key << "observe" << YAML::Value;
  texts(out, e.observe);
  out << YAML::Key << "terminate_if" << YAML::Value;
  texts(out, e.terminate_if);
  out << YAML::Key << "success_if" << YAML::Value << e.success_if;
  out << YAML::Key << "error" << YAML::Value << e.error;
  out << YAML::Key << "normalize_actions" << YAML::Value << e.normalize_actions;
  out << YAML::Key << "actions" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& a : e.actions) numbers(out, a);
  out << YAML::EndSeq;
  out << YAML::Key << "sensors" << YAML::Value;
  if (e.sensors.empty()) out << YAML::Flow;
  out << YAML::BeginSeq;
  for (const auto& s : e.sensors) {
    out << YAML::BeginMap;
    out << YAML::Key << "type" << YAML::Value << s.type;
    out << YAML::Key << "variable" << YAML::Value << s.variable;
    if (s.type == "encoder") {
      out << YAML::Key << "resolution" << YAML::Value << num(s.resolution);
      if (!s.velocity.empty()) out << YAML::Key << "velocity" << YAML::Value << s.velocity;
    } else if (s.type == "drop") {
      out << YAML::Key << "probability" << YAML::Value << num(s.probability);
    } else if (s.type == "freeze") {
      out << YAML::Key << "from" << YAML::Value << num(s.from);
      out << YAML::Key << "until" << YAML::Value << num(s.until);
    } else {
      out << YAML::Key << "sigma" << YAML::Value << num(s.sigma);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  // Only when set, so that the resolved configs (and checkpoints) of undisturbed scenarios
  // keep their text.
  if (!e.disturbances.empty()) {
    out << YAML::Key << "disturbances" << YAML::Value << YAML::BeginSeq;
    for (const auto& d : e.disturbances) disturbance(out, d);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

void reward(YAML::Emitter& out, const RewardConfig& r) {
  out << YAML::BeginMap;
  out << YAML::Key << "term" << YAML::Value << r.term;
  for (const auto& [k, v] : r.values) out << YAML::Key << k << YAML::Value << v;
  if (!r.terms.empty()) {
    out << YAML::Key << "terms" << YAML::Value << YAML::BeginSeq;
    for (const auto& t : r.terms) reward(out, t);
    out << YAML::EndSeq;
  }
  if (!r.weights.empty()) {
    out << YAML::Key << "weights" << YAML::Value;
    numbers(out, r.weights);
  }
  out << YAML::EndMap;
}

void control(YAML::Emitter& out, const ControlConfig& c) {
  out << YAML::BeginMap;
  out << YAML::Key << "lqr" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "q" << YAML::Value;
  numbers(out, c.lqr.q);
  out << YAML::Key << "r" << YAML::Value;
  numbers(out, c.lqr.r);
  out << YAML::Key << "goal" << YAML::Value;
  named(out, c.lqr.goal, [](double v) { return num(v); });
  out << YAML::Key << "sampled" << YAML::Value << c.lqr.sampled;
  out << YAML::EndMap;
  out << YAML::Key << "pd" << YAML::Value;
  if (c.pd.empty()) out << YAML::Flow;
  out << YAML::BeginSeq;
  for (const auto& pd : c.pd) {
    out << YAML::BeginMap;
    out << YAML::Key << "input" << YAML::Value << pd.input;
    out << YAML::Key << "error" << YAML::Value << pd.error;
    out << YAML::Key << "rate" << YAML::Value << pd.rate;
    out << YAML::Key << "kp" << YAML::Value << num(pd.kp);
    out << YAML::Key << "kd" << YAML::Value << num(pd.kd);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
}

void learner(YAML::Emitter& out, const LearnerConfig& l) {
  out << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << l.type;
  for (const auto& [k, v] : l.values) {
    out << YAML::Key << k << YAML::Value;
    if (!v.empty() && v.front() == '[') {
      out << YAML::Flow << YAML::BeginSeq;
      for (const auto& item : YAML::Load(v)) out << item.as<std::string>();
      out << YAML::EndSeq;
    } else {
      out << v;
    }
  }
  out << YAML::EndMap;
}

void train(YAML::Emitter& out, const TrainConfig& t) {
  out << YAML::BeginMap;
  out << YAML::Key << "steps" << YAML::Value << t.steps;
  // Only when set, so that resolved configs (and checkpoints) of step-budgeted runs keep
  // their text.
  if (t.episodes > 0) out << YAML::Key << "episodes" << YAML::Value << t.episodes;
  out << YAML::Key << "seeds" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (auto seed : t.seeds) out << seed;
  out << YAML::EndSeq;
  out << YAML::Key << "n_envs" << YAML::Value << t.n_envs;
  out << YAML::Key << "eval" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "every" << YAML::Value << t.eval.every;
  out << YAML::Key << "episodes" << YAML::Value << t.eval.episodes;
  out << YAML::EndMap;
  out << YAML::Key << "checkpoint_every" << YAML::Value << t.checkpoint_every;
  // Only when set (as episodes), so resolved configs of runs without a rule keep their text.
  if (t.stop_when.active()) {
    out << YAML::Key << "stop_when" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "metric" << YAML::Value << t.stop_when.metric;
    out << YAML::Key << "at_least" << YAML::Value << num(t.stop_when.at_least);
    if (t.stop_when.metric == "train_mean_return")
      out << YAML::Key << "window" << YAML::Value << t.stop_when.window;
    out << YAML::EndMap;
  }
  if (t.keep_best) out << YAML::Key << "keep_best" << YAML::Value << true;  // only when set
  if (t.updates_every > 0) out << YAML::Key << "updates_every" << YAML::Value << t.updates_every;
  out << YAML::EndMap;
}

void metrics(YAML::Emitter& out, const ControlMetricsConfig& m) {
  out << YAML::BeginMap;
  for (const auto& [k, v] : control_metrics_schema().write(m))
    out << YAML::Key << k << YAML::Value << v;
  out << YAML::Key << "limits" << YAML::Value;
  if (m.limits.empty()) out << YAML::Flow;
  out << YAML::BeginMap;
  for (const auto& [name, range] : m.limits)
    out << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginSeq << num(range.first)
        << num(range.second) << YAML::EndSeq;
  out << YAML::EndMap;
  out << YAML::EndMap;
}

}  // namespace

std::string scenario_to_yaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::Comment(
      "Fully resolved scenario: every default filled in (docs/scenario-format.md)");
  out << YAML::Newline;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "description" << YAML::Value << s.description;
  out << YAML::Key << "plant" << YAML::Value;
  plant(out, s.plant);
  out << YAML::Key << "env" << YAML::Value;
  env(out, s.env);
  if (!s.reward.term.empty()) {
    out << YAML::Key << "reward" << YAML::Value;
    reward(out, s.reward);
  }
  out << YAML::Key << "control" << YAML::Value;
  control(out, s.control);
  if (!s.learner.type.empty()) {
    out << YAML::Key << "learner" << YAML::Value;
    learner(out, s.learner);
  }
  out << YAML::Key << "train" << YAML::Value;
  train(out, s.train);
  // Only when set, so that resolved configs (and checkpoints) written before the section
  // existed keep their text.
  if (!(s.metrics == ControlMetricsConfig{})) {
    out << YAML::Key << "metrics" << YAML::Value;
    metrics(out, s.metrics);
  }
  out << YAML::EndMap;
  if (!out.good()) throw ScenarioError("cannot write the scenario as YAML: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace rlx
