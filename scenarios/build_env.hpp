#pragma once
// Assembles the runtime objects a scenario describes: plant (from plants/), integrator,
// env (core/) and reward (rewards/). Build-time errors become ScenarioError with the
// file:line:col of the key at fault.
#include <memory>

#include "core/control/metric_recorder.hpp"
#include "core/env/env.hpp"
#include "scenarios/scenario.hpp"

namespace rlx {

// The plant with the scenario's parameter overrides applied.
std::unique_ptr<Plant> make_plant(const PlantConfig& cfg);

// The plant's description (the registry's, an ode plant's as written in the scenario, or a
// mujoco plant's from its model file).
PlantInfo plant_info(const PlantConfig& cfg);

// Integrator config with the plant's defaults filled in (method, substeps).
IntegratorConfig resolved_integrator(const PlantConfig& cfg);
double resolved_dt(const PlantConfig& cfg);

std::unique_ptr<Env> make_env(const Scenario& s);

// The recorder of the scenario's control metrics on `env` (which must outlive it).
std::unique_ptr<MetricRecorder> make_metric_recorder(const Scenario& s, Env& env);

}  // namespace rlx
