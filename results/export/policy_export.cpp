#include "results/export/policy_export.hpp"

#include <cstdlib>

#include "core/io/safetensors.hpp"
#include "learners/registry.hpp"
#include "results/checkpoint/checkpoint_format.hpp"
#include "results/checkpoint/checkpoint_path.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/build_env.hpp"

namespace rlx {

ChannelColumns channel_columns(const std::vector<ExportedChannel>& channels) {
  ChannelColumns c;
  for (const auto& q : channels) {
    c.names.push_back(q.name);
    c.units.push_back(q.unit);
    c.lo.push_back(q.lo);
    c.hi.push_back(q.hi);
  }
  return c;
}

std::string exportable_learners() {
  // Kept in step with the learners that override Learner::policy_graph; tests/test_export.cpp
  // checks this list against every registered learner.
  return "a2c, a2c_meur, ddpg, dqn, dqn_continuous, ppo, reinforce, sac, td3";
}

ExportedPolicy load_exported_policy(const std::string& path) {
  const std::string checkpoint = checkpoint_file(path);  // a trial directory's, too
  const TensorStore store = load_safetensors(checkpoint);
  const Scenario s = stored_scenario(store, checkpoint);
  const auto env = make_env(s);
  Rng init_rng(0);
  const auto learner = make_learner(s, *env, s.train.n_envs, init_rng);
  try {
    learner->load(store);
  } catch (const std::exception& e) {  // any load failure names the tensor
    throw CheckpointError("'" + checkpoint + "': " + e.what());
  }
  auto graph = learner->policy_graph();
  if (!graph)
    throw ExportError("learner '" + learner->name() + "' of '" + checkpoint +
                      "' has no network policy to export; exportable: " + exportable_learners());

  ExportedPolicy p;
  p.graph = std::move(*graph);
  p.scenario_name = s.name;
  p.learner = learner->name();
  p.checkpoint = checkpoint;
  if (const auto st = store.metadata().find("rlx.step"); st != store.metadata().end())
    p.trained_steps = std::atol(st->second.c_str());
  const PlantInfo& info = env->plant().info();
  p.obs_names = env->obs_names();
  for (const std::string& n : p.obs_names) {
    std::string unit;
    for (const Quantity& q : info.states)
      if (q.name == n) unit = q.unit;
    p.obs_units.push_back(unit);
  }
  for (const Quantity& q : info.inputs) p.inputs.push_back({q.name, q.unit, q.lo, q.hi});
  p.normalize_actions = env->config().normalize_actions;
  p.discrete_actions = env->config().actions;
  if (p.graph.obs_dim() != env->obs_dim())
    throw ExportError("'" + checkpoint + "': the policy network takes " +
                      std::to_string(p.graph.obs_dim()) + " observations, the env gives " +
                      std::to_string(env->obs_dim()));
  return p;
}

}  // namespace rlx
