#include "scenarios/build_env.hpp"

#include "core/config_error.hpp"
#include "plants/mujoco/mujoco_plant.hpp"
#include "plants/ode_plant.hpp"
#include "plants/registry.hpp"

namespace rlx {

std::unique_ptr<Plant> make_plant(const PlantConfig& cfg) {
  if (cfg.type == OdePlant::kType) {
    if (!cfg.ode) throw ConfigError("plant.type", "type ode without its states and derivatives");
    return std::make_unique<OdePlant>(*cfg.ode, cfg.params);
  }
  if (cfg.type == MujocoPlant::kType) {
    if (!cfg.mujoco) throw ConfigError("plant.type", "type mujoco without its model file");
    return std::make_unique<MujocoPlant>(*cfg.mujoco);
  }
  return find_plant(cfg.type).make(cfg.params);
}

PlantInfo plant_info(const PlantConfig& cfg) {
  if (cfg.type == OdePlant::kType || cfg.type == MujocoPlant::kType) return make_plant(cfg)->info();
  return find_plant(cfg.type).info();
}

IntegratorConfig resolved_integrator(const PlantConfig& cfg) {
  IntegratorConfig ic = cfg.integrator;
  if (!ic.method.empty() && ic.substeps != 0) return ic;  // loaded scenarios: always
  const PlantInfo info = plant_info(cfg);
  if (ic.method.empty()) ic.method = info.default_integrator;
  if (ic.substeps == 0) ic.substeps = info.default_substeps;
  return ic;
}

double resolved_dt(const PlantConfig& cfg) {
  return cfg.dt > 0 ? cfg.dt : plant_info(cfg).default_dt;
}

std::unique_ptr<Env> make_env(const Scenario& s) {
  try {
    auto plant = make_plant(s.plant);
    std::unique_ptr<Integrator> integrator;
    try {
      integrator = make_integrator(resolved_integrator(s.plant), plant->info());
    } catch (const std::invalid_argument& e) {
      throw ConfigError("plant.integrator.method", e.what());
    }
    auto env =
        std::make_unique<Env>(std::move(plant), std::move(integrator), resolved_dt(s.plant), s.env);
    if (!s.reward.term.empty()) env->set_reward(build_reward(s.reward, env->vars(), "reward"));
    return env;
  } catch (const ConfigError& e) {
    throw ScenarioError(s.where(e.key()) + ": " + e.key() + ": " + e.what());
  }
}

std::unique_ptr<MetricRecorder> make_metric_recorder(const Scenario& s, Env& env) {
  try {
    return std::make_unique<MetricRecorder>(env, s.metrics);
  } catch (const ConfigError& e) {
    throw ScenarioError(s.where(e.key()) + ": " + e.key() + ": " + e.what());
  }
}

}  // namespace rlx
