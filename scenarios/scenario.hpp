#pragma once
// Typed configuration of one scenario file. Only scenarios/ reads YAML; everything else
// receives these plain structs (docs/architecture.md, principle 3: one struct per component).
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/config/schema.hpp"
#include "core/control/control_metrics.hpp"
#include "core/control/controller_config.hpp"
#include "core/env/env_config.hpp"
#include "core/learn/train_config.hpp"
#include "core/sim/integrator.hpp"
#include "learners/registry.hpp"
#include "plants/mujoco/mujoco_plant.hpp"
#include "plants/ode_plant.hpp"
#include "rewards/registry.hpp"

namespace rlx {

struct PlantConfig {
  std::string type;  // registry name
  // The plant's parameters as text (name -> value), read through its schema; loaded, every
  // parameter in schema order (the resolved config), numbers in shortest round-trip form.
  OptionValues params;
  IntegratorConfig integrator;
  double dt = 0.0;  // control period [s]; 0 = the plant's default
  // type "ode": the plant written in the scenario (params above are its parameter values,
  // which override the spec's). Empty for the registry's plants.
  std::optional<OdePlantSpec> ode;
  // type "mujoco": the MJCF file (absolute: the resolved config reloads it from anywhere) and
  // the bodies whose positions are outputs. Empty for other plants.
  std::optional<MujocoPlantSpec> mujoco;

  bool operator==(const PlantConfig&) const = default;
};

// Where a key was written: for messages of the form file:line:col.
struct SourceLocation {
  std::string file;
  int line = 0;  // 1-based
  int column = 0;
};

struct Scenario {
  std::string name;
  std::string description;
  PlantConfig plant;
  EnvConfig env;
  RewardConfig reward;  // term empty = no reward (zero)
  ControlConfig control;
  LearnerConfig learner;  // type empty = none (simulate and validate only)
  TrainConfig train;
  ControlMetricsConfig metrics;  // control metrics of eval, simulate and sweeps

  std::string source_file;
  // Dotted key path ("env.observe[2]", "reward.terms[0].scale") -> where it was written.
  std::map<std::string, SourceLocation> locations;

  // "file:line:col" for a key, or its nearest written parent, or the file name.
  std::string where(const std::string& key) const;
};

// Bad input: the message already names file:line:col, the key, what was expected and the
// nearest valid choice. The CLI prints it and exits 2.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Loads and validates a scenario. `overrides` are "dotted.key=value" strings (--set),
// applied to the YAML before validation so they get the same checks.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

// Same, from text (tests); `name` stands in for the file name in messages.
Scenario load_scenario_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides = {});

// The fully resolved scenario (every default filled in) as YAML that re-loads to equal structs.
std::string scenario_to_yaml(const Scenario& s);

}  // namespace rlx
