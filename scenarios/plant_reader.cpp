// The `plant:` section: the plant type, its parameters checked against its options where they
// were written, the integrator and the control period.
#include "scenarios/plant_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/config/schema.hpp"
#include "core/config_error.hpp"

namespace rlx::scenario_detail {

namespace {

const PlantInfo& read_plant_type(Reader& r, const Entry& e) {
  const std::string type = r.text(e.value, e.path);
  std::vector<std::string> names;
  for (const auto& p : plant_registry()) {
    if (p.info().name == type) return p.info();
    names.push_back(p.info().name);
  }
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

}  // namespace

const PlantInfo& read_plant(Reader& r, const Entry& section, PlantConfig& pc) {
  const auto es = r.entries(section.value, section.path, {"type", "params", "integrator", "dt"});
  const Entry* type = find_entry(es, "type");
  if (!type) {
    std::vector<std::string> names;
    for (const auto& p : plant_registry()) names.push_back(p.info().name);
    r.fail(section.value.IsMap() ? section.value : section.key_node, section.path,
           "missing required key 'type'", "type: one of " + join_names(names));
  }
  const PlantInfo& info = read_plant_type(r, *type);
  pc.type = info.name;
  const Entry* params = find_entry(es, "params");
  pc.params = read_plant_params(r, params, find_plant(info.name));  // defaults when absent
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
