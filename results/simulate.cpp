#include "results/simulate.hpp"

#include <algorithm>

#include "core/config_error.hpp"
#include "core/control/scripted_policy.hpp"
#include "results/csv.hpp"
#include "scenarios/build_env.hpp"

namespace rlx {

SimulateResult simulate(const Scenario& s, const SimulateOptions& opt) {
  auto env = make_env(s);
  std::unique_ptr<ScriptedPolicy> policy;
  try {
    policy = make_scripted_policy(opt.policy, *env, s.control);
  } catch (const ConfigError& e) {
    throw ScenarioError(s.where(e.key()) + ": " + e.key() + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(std::string("--policy: ") + e.what());
  }
  const PlantInfo& info = env->plant().info();
  std::vector<std::string> header{"t"};
  for (const auto& q : info.states) header.push_back(q.name);
  for (const auto& q : info.inputs) header.push_back(q.name);
  header.push_back("reward");
  for (const auto& o : env->obs_names()) header.push_back("obs:" + o);
  CsvWriter csv(header);

  Rng rng(opt.seed);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
  std::vector<double> u(static_cast<std::size_t>(env->act_dim()));
  env->reset(rng, obs.data());
  const long steps = opt.steps > 0 ? opt.steps : env->config().max_steps;
  SimulateResult res;
  double last_reward = 0.0;
  auto write_row = [&](bool with_input) {
    csv.add(env->time());
    for (double v : env->state()) csv.add(v);
    for (std::size_t i = 0; i < u.size(); ++i) with_input ? csv.add(u[i]) : csv.add(std::string());
    csv.add(last_reward);
    for (double v : obs) csv.add(v);
    csv.end_row();
  };
  for (long k = 0; k < steps; ++k) {
    policy->act(*env, rng, u.data());
    // Record the input the plant receives, after clipping to its bounds.
    for (std::size_t i = 0; i < u.size(); ++i)
      u[i] = std::clamp(u[i], info.inputs[i].lo, info.inputs[i].hi);
    write_row(true);
    StepResult r;
    try {
      r = env->step_input(u.data(), rng, obs.data());
    } catch (const IntegrationError& e) {
      res.failure = e.what();
      break;
    }
    last_reward = r.reward;
    res.total_reward += r.reward;
    ++res.steps;
    if (r.terminated) {
      res.terminated = true;
      break;
    }
  }
  if (res.failure.empty()) write_row(false);
  res.csv = csv.text();
  res.final_state = env->state();
  return res;
}

}  // namespace rlx
