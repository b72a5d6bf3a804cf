// The `plant:` section: the plant type, its parameters checked against its options where they
// were written, the integrator and the control period.
#include "scenarios/plant_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/config/schema.hpp"
#include "core/config_error.hpp"
#include "plants/mujoco/mujoco_plant.hpp"
#include "plants/ode_plant.hpp"

namespace rlx::scenario_detail {

namespace {

std::vector<std::string> plant_type_names() {
  std::vector<std::string> names;
  for (const auto& p : plant_registry()) names.push_back(p.info().name);
  names.push_back(OdePlant::kType);
  names.push_back(MujocoPlant::kType);
  std::sort(names.begin(), names.end());
  return names;
}

const PlantInfo& read_plant_type(Reader& r, const Entry& e) {
  const std::string type = r.text(e.value, e.path);
  std::vector<std::string> names = plant_type_names();
  for (const auto& p : plant_registry())
    if (p.info().name == type) return p.info();
  r.fail_unknown(e.value, e.path, "unknown plant", type, names);
}

// Validated by building the plant through its schema (names, types, ranges and the plant's
// own cross-checks); a ConfigError points at the entry it names. The resolved values list
// every parameter in schema order, so the written-back config shows them all.
OptionValues read_plant_params(Reader& r, const Entry* e, const PlantEntry& plant) {
  OptionValues written;
  std::vector<Entry> es;
  if (e) es = r.named_entries(e->value, e->path);
  for (const auto& pe : es) written.emplace_back(pe.key, r.text(pe.value, pe.path));
  try {
    return plant.make(written)->param_values();
  } catch (const ConfigError& err) {
    const auto& options = plant.info().params;
    for (const auto& pe : es) {
      if ("plant.params." + pe.key != err.key()) continue;
      const bool known = std::any_of(options.begin(), options.end(),
                                     [&](const OptionInfo& o) { return o.name == pe.key; });
      r.fail(known ? pe.value : pe.key_node, pe.path, err.what());
    }
    r.fail(e ? e->value : YAML::Node(), e ? e->path : "plant.params", err.what());
  }
}

void read_integrator(Reader& r, const Entry& e, const PlantInfo& info, IntegratorConfig& ic) {
  for (const auto& ie :
       r.entries(e.value, e.path, {"method", "rtol", "atol", "substeps", "max_step"})) {
    if (ie.key == "method") {
      ic.method = r.text(ie.value, ie.path);
      std::vector<std::string> names;
      for (const auto& m : integrator_registry()) names.push_back(m.name);
      // The plant's own default (e.g. `discrete`) is always accepted.
      if (!contains(names, ic.method) && ic.method != info.default_integrator)
        r.fail_unknown(ie.value, ie.path, "unknown integrator", ic.method, names);
    } else if (ie.key == "rtol") {
      ic.rtol = r.number_in(ie.value, ie.path, 0.0, kInf, true);
    } else if (ie.key == "atol") {
      ic.atol = r.number_in(ie.value, ie.path, 0.0, kInf, true);
    } else if (ie.key == "substeps") {
      ic.substeps = r.integer(ie.value, ie.path, 1);
    } else {
      ic.max_step = r.number_in(ie.value, ie.path, 0.0, kInf);
    }
  }
}

// --- type: ode -------------------------------------------------------------------------

// Where each key the plant may name in a ConfigError was written.
using NodeMap = std::map<std::string, YAML::Node>;

bool is_inf_text(const std::string& t) {
  return t == "inf" || t == ".inf" || t == "+inf" || t == "+.inf" || t == "-inf" || t == "-.inf";
}

// [lo, hi] as two texts (numbers, inf, or formulas over the parameters, evaluated when the
// plant is built).
void read_range_texts(Reader& r, const Entry& e, std::string& lo, std::string& hi) {
  const auto xs = r.elements(e.value, e.path);
  if (xs.size() != 2)
    r.fail(e.value, e.path, "is " + describe(e.value),
           "[lo, hi], e.g. [-10, 10] or [-u_max, u_max]");
  lo = trim(r.text(xs[0], index_path(e.path, 0)));
  hi = trim(r.text(xs[1], index_path(e.path, 1)));
}

// A state or input: {name, unit, doc, range, default}, or just its name.
OdeQuantitySpec read_quantity(Reader& r, const YAML::Node& n, const std::string& path,
                              NodeMap& nodes) {
  OdeQuantitySpec q;
  if (n.IsScalar()) {
    q.name = trim(n.Scalar());
    nodes[path + ".name"] = n;
    return q;
  }
  if (!n.IsMap())
    r.fail(n, path, "is " + describe(n),
           "{name: x, unit: m, range: [lo, hi], doc: ..., default: 0}");
  const auto es = r.entries(n, path, {"name", "unit", "doc", "range", "default"});
  if (!find_entry(es, "name"))
    r.fail(n, path, "missing required key 'name'", "{name: x, unit: m, ...}");
  for (const auto& e : es) {
    nodes[e.path] = e.value;
    if (e.key == "name") q.name = trim(r.text(e.value, e.path));
    if (e.key == "unit") q.unit = r.text(e.value, e.path);
    if (e.key == "doc") q.doc = r.text(e.value, e.path);
    if (e.key == "range") read_range_texts(r, e, q.lo, q.hi);
    if (e.key == "default") q.initial = r.number(e.value, e.path);
  }
  return q;
}

double read_bound(Reader& r, const YAML::Node& n, const std::string& path) {
  const std::string t = n.IsScalar() ? trim(n.Scalar()) : "";
  if (is_inf_text(t)) return t[0] == '-' ? -kInf : kInf;
  return r.number(n, path);
}

// name: value, or name: {value, unit, doc, range}.
OdeParamSpec read_param(Reader& r, const Entry& pe, NodeMap& nodes) {
  OdeParamSpec p;
  p.name = pe.key;
  nodes[pe.path] = pe.value;
  if (!pe.value.IsMap()) {
    p.value = r.number(pe.value, pe.path);
    return p;
  }
  const auto es = r.entries(pe.value, pe.path, {"value", "unit", "doc", "range"});
  if (!find_entry(es, "value"))
    r.fail(pe.value, pe.path, "missing required key 'value'", "{value: 0.3553, unit: kg, ...}");
  for (const auto& e : es) {
    if (e.key == "value") {
      p.value = r.number(e.value, e.path);
      nodes[pe.path] = e.value;
    }
    if (e.key == "unit") p.unit = r.text(e.value, e.path);
    if (e.key == "doc") p.doc = r.text(e.value, e.path);
    if (e.key == "range") {
      const auto xs = r.elements(e.value, e.path);
      if (xs.size() != 2) r.fail(e.value, e.path, "is " + describe(e.value), "[lo, hi]");
      p.lo = read_bound(r, xs[0], index_path(e.path, 0));
      p.hi = read_bound(r, xs[1], index_path(e.path, 1));
    }
  }
  return p;
}

// name: formula, or (outputs) name: {formula, unit, doc}.
OdeFormulaSpec read_formula_entry(Reader& r, const Entry& e, bool documented, NodeMap& nodes) {
  OdeFormulaSpec f;
  f.name = e.key;
  nodes[e.path] = e.value;
  if (!documented || !e.value.IsMap()) {
    f.formula = r.formula(e.value, e.path);
    return f;
  }
  const auto es = r.entries(e.value, e.path, {"formula", "unit", "doc"});
  const Entry* fe = find_entry(es, "formula");
  if (!fe) r.fail(e.value, e.path, "missing required key 'formula'", "{formula: ..., unit: ...}");
  for (const auto& x : es) {
    if (x.key == "formula") {
      f.formula = r.formula(x.value, x.path);
      nodes[e.path] = x.value;
    }
    if (x.key == "unit") f.unit = r.text(x.value, x.path);
    if (x.key == "doc") f.doc = r.text(x.value, x.path);
  }
  return f;
}

PlantInfo read_ode_plant(Reader& r, const std::vector<Entry>& es, const Entry& section,
                         PlantConfig& pc) {
  OdePlantSpec spec;
  NodeMap nodes;
  for (const auto& e : es) {
    nodes[e.path] = e.value;
    if (e.key == "summary") spec.summary = r.text(e.value, e.path);
    if (e.key == "states" || e.key == "inputs") {
      auto& list = e.key == "states" ? spec.states : spec.inputs;
      const auto xs = r.elements(e.value, e.path);
      for (std::size_t i = 0; i < xs.size(); ++i)
        list.push_back(read_quantity(r, xs[i], index_path(e.path, i), nodes));
    }
    if (e.key == "params")
      for (const auto& pe : r.named_entries(e.value, e.path))
        spec.params.push_back(read_param(r, pe, nodes));
    if (e.key == "derivatives")
      for (const auto& de : r.named_entries(e.value, e.path))
        spec.derivatives.push_back(read_formula_entry(r, de, false, nodes));
    if (e.key == "outputs")
      for (const auto& oe : r.named_entries(e.value, e.path))
        spec.outputs.push_back(read_formula_entry(r, oe, true, nodes));
  }
  try {
    const OdePlant plant(spec);
    pc.params = plant.param_values();
    pc.ode = spec;
    return plant.info();
  } catch (const ConfigError& err) {
    // The key at fault, or its nearest parent that was written.
    std::string k = err.key();
    while (!k.empty()) {
      if (const auto it = nodes.find(k); it != nodes.end())
        r.fail(it->second, err.key(), err.what());
      const auto cut = k.find_last_of(".[");
      if (cut == std::string::npos) break;
      k.resize(cut);
    }
    r.fail(section.value, err.key(), err.what());
  }
}

// --- type: mujoco ----------------------------------------------------------------------

// model: the MJCF file, relative to the scenario file (or absolute); bodies: names whose
// positions become outputs. The path is stored absolute and normalised, so the resolved
// config (config.yaml beside a checkpoint) reloads the same file from any directory.
PlantInfo read_mujoco_plant(Reader& r, const std::vector<Entry>& es, const Entry& section,
                            PlantConfig& pc) {
  MujocoPlantSpec spec;
  NodeMap nodes;
  const Entry* model = find_entry(es, "model");
  if (!model)
    r.fail(section.value, section.path, "missing required key 'model'",
           "model: FILE.xml (an MJCF file, relative to the scenario file)");
  for (const auto& e : es) {
    if (e.key == "model") {
      const std::string text = trim(r.text(e.value, e.path));
      if (text.empty()) r.fail(e.value, e.path, "is empty", "model: FILE.xml");
      namespace fs = std::filesystem;
      fs::path p(text);
      if (p.is_relative()) p = fs::path(r.file()).parent_path() / p;
      spec.model = fs::absolute(p).lexically_normal().string();
      nodes["plant.model"] = e.value;
    }
    if (e.key == "bodies") {
      const auto xs = r.elements(e.value, e.path);
      for (std::size_t i = 0; i < xs.size(); ++i) {
        spec.bodies.push_back(trim(r.text(xs[i], index_path(e.path, i))));
        nodes[index_path(e.path, i)] = xs[i];
      }
    }
  }
  try {
    const MujocoPlant plant(spec);
    pc.mujoco = spec;
    return plant.info();
  } catch (const ConfigError& err) {
    const auto it = nodes.find(err.key());
    r.fail(it != nodes.end() ? it->second : section.value, err.key(), err.what());
  }
}

}  // namespace

PlantInfo read_plant(Reader& r, const Entry& section, PlantConfig& pc) {
  const auto written = r.named_entries(section.value, section.path);
  const Entry* type = find_entry(written, "type");
  if (!type)
    r.fail(section.value.IsMap() ? section.value : section.key_node, section.path,
           "missing required key 'type'", "type: one of " + join_names(plant_type_names()));
  const bool ode = r.text(type->value, type->path) == OdePlant::kType;
  const bool mujoco = r.text(type->value, type->path) == MujocoPlant::kType;
  std::vector<std::string> keys = {"type", "params", "integrator", "dt"};
  if (ode)
    for (const char* k : {"summary", "states", "inputs", "derivatives", "outputs"})
      keys.push_back(k);
  if (mujoco) keys = {"type", "model", "bodies", "integrator", "dt"};  // no parameters
  const auto es = r.entries(section.value, section.path, keys);
  PlantInfo info;
  if (ode) {
    pc.type = OdePlant::kType;
    info = read_ode_plant(r, es, section, pc);
  } else if (mujoco) {
    pc.type = MujocoPlant::kType;
    info = read_mujoco_plant(r, es, section, pc);
  } else {
    info = read_plant_type(r, *type);
    pc.type = info.name;
    const Entry* params = find_entry(es, "params");
    pc.params = read_plant_params(r, params, find_plant(info.name));  // defaults when absent
  }
  for (const auto& e : es) {
    if (e.key == "integrator") read_integrator(r, e, info, pc.integrator);
    if (e.key == "dt") pc.dt = r.number_in(e.value, e.path, 0.0, kInf, true);
  }
  // Resolve the plant's defaults so the written-back config says what actually ran.
  if (pc.integrator.method.empty()) pc.integrator.method = info.default_integrator;
  if (pc.integrator.substeps == 0) pc.integrator.substeps = info.default_substeps;
  if (pc.dt == 0.0) pc.dt = info.default_dt;
  return info;
}

}  // namespace rlx::scenario_detail
