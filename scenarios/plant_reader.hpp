#pragma once
// Private to scenarios/: the `plant:` section of a scenario.
#include "plants/registry.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/yaml_reader.hpp"

namespace rlx::scenario_detail {

// Fills `pc` (every parameter resolved, in schema order; the plant's default integrator, substeps
// and dt where not written) and returns the plant's description. Throws ScenarioError located
// at the offending key or value.
// For `type: ode` the plant is read from the scenario (states, inputs, params, derivatives,
// outputs) into pc.ode and built once here, so a formula error is reported at load time.
PlantInfo read_plant(Reader& r, const Entry& section, PlantConfig& pc);

}  // namespace rlx::scenario_detail
