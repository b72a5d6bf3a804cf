#include "results/eval/simulate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iterator>
#include <memory>
#include <utility>

#include "core/config_error.hpp"
#include "core/io/safetensors.hpp"
#include "plants/scripted_policies.hpp"
#include "results/eval/checkpoint_policy.hpp"
#include "results/table/csv.hpp"
#include "scenarios/build_env.hpp"

namespace rlx {

const std::vector<std::string>& scripted_policy_names() {
  static const std::vector<std::string> names{"zero", "random", "lqr",
                                              "pd",   "grasp",  "grasp_early"};
  return names;
}

namespace {

// The input of the policy for the env's current state and observation, in plant units.
using InputRule = std::function<void(Env&, const std::vector<double>& obs, Rng&, double* u)>;

InputRule make_input_rule(const Scenario& s, Env& env, const SimulateOptions& opt) {
  const auto& scripted = scripted_policy_names();
  if (std::find(scripted.begin(), scripted.end(), opt.policy) != scripted.end()) {
    std::shared_ptr<ScriptedPolicy> p;
    try {
      p = make_scripted_policy(opt.policy, env, s.control);
    } catch (const ConfigError& e) {
      throw ScenarioError(s.where(e.key()) + ": " + e.key() + ": " + e.what());
    }
    return [p](Env& e, const std::vector<double>&, Rng& rng, double* u) { p->act(e, rng, u); };
  }
  if (std::error_code ec; !std::filesystem::exists(opt.policy, ec))  // a file, a directory
    throw ScenarioError("--policy " + opt.policy + ": " +
                        unknown_name_message("controller", opt.policy, scripted) +
                        ", or the path of a checkpoint.safetensors (no such file)");
  auto p = std::make_shared<CheckpointPolicy>(opt.policy, env);
  const bool stochastic = opt.stochastic;
  return [p, stochastic](Env& e, const std::vector<double>& obs, Rng& rng, double* u) {
    p->input(e, obs, stochastic, rng, u);
  };
}

}  // namespace

SimulateResult simulate(const Scenario& s, const SimulateOptions& opt) {
  auto env = make_env(s);
  const InputRule policy = make_input_rule(s, *env, opt);
  auto recorder = make_metric_recorder(s, *env);
  const PlantInfo& info = env->plant().info();
  std::vector<std::string> header{"t"};
  for (const auto& q : info.states) header.push_back(q.name);
  // A simulator plant's outputs (contact flags, poses) after its states; none for ODE plants.
  std::vector<const double*> outputs;
  for (const auto& q : info.outputs) {
    header.push_back(q.name);
    outputs.push_back(env->vars().address(env->vars().find(q.name)));
  }
  for (const auto& q : info.inputs) header.push_back(q.name);
  header.push_back("reward");
  for (const auto& o : env->obs_names()) header.push_back("obs:" + o);
  // Rows are formatted as CsvWriter formats them (fmt's shortest round-trip "{}" for a
  // number) into `rows`, which goes to the sink whenever it passes 64 KiB.
  constexpr std::size_t kChunk = 1 << 16;
  const bool streaming = static_cast<bool>(opt.trajectory_sink);
  std::string rows = CsvWriter(header).text();
  auto flush = [&] {
    if (streaming && !rows.empty()) {
      opt.trajectory_sink(rows);
      rows.clear();
    }
  };

  Rng rng(opt.seed);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
  std::vector<double> u(static_cast<std::size_t>(env->act_dim()));
  env->reset(rng, obs.data());
  recorder->on_reset();
  const long steps = opt.steps > 0 ? opt.steps : env->config().max_steps;
  SimulateResult res;
  double last_reward = 0.0;
  auto out = std::back_inserter(rows);
  auto write_row = [&](bool with_input) {
    fmt::format_to(out, "{}", env->time());
    for (double v : env->state()) fmt::format_to(out, ",{}", v);
    for (const double* y : outputs) fmt::format_to(out, ",{}", *y);
    for (std::size_t i = 0; i < u.size(); ++i)
      with_input ? fmt::format_to(out, ",{}", u[i]) : fmt::format_to(out, ",");
    fmt::format_to(out, ",{}", last_reward);
    for (double v : obs) fmt::format_to(out, ",{}", v);
    rows += '\n';
    if (rows.size() >= kChunk) flush();
  };
  for (long k = 0; k < steps; ++k) {
    policy(*env, obs, rng, u.data());
    for (double v : u)
      if (!std::isfinite(v)) {
        res.failure = "the policy gave a non-finite input";
        break;
      }
    if (!res.failure.empty()) break;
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
    recorder->on_step();
    last_reward = r.reward;
    res.total_reward += r.reward;
    ++res.steps;
    if (r.terminated) {
      res.terminated = true;
      break;
    }
  }
  if (res.failure.empty()) write_row(false);
  flush();
  if (env->has_success()) res.success = env->success() ? 1 : 0;
  const bool defines_secure = std::any_of(s.env.define.begin(), s.env.define.end(),
                                          [](const auto& d) { return d.first == "secure"; });
  if (defines_secure) res.secure = env->vars()[env->vars().find("secure")] != 0.0 ? 1 : 0;
  if (!streaming) res.csv = std::move(rows);
  res.final_state = env->state();
  res.metrics = recorder->metrics();
  return res;
}

std::string trajectory_units_csv(const Scenario& s) {
  auto env = make_env(s);
  const PlantInfo& info = env->plant().info();
  CsvWriter csv({"column", "unit"});
  csv.add(std::string("t")).add(std::string("s")).end_row();
  for (const auto& q : info.states) csv.add(q.name).add(q.unit).end_row();
  for (const auto& q : info.outputs) csv.add(q.name).add(q.unit).end_row();
  for (const auto& q : info.inputs) csv.add(q.name).add(q.unit).end_row();
  csv.add(std::string("reward")).add(std::string()).end_row();
  return csv.text();
}

std::string simulate_metrics_csv(const std::vector<std::string>& labels,
                                 const std::vector<SimulateResult>& runs) {
  std::vector<std::string> header{"policy", "return", "steps", "terminated", "failure"};
  const bool success = !runs.empty() && runs.front().success >= 0;
  const bool secure = !runs.empty() && runs.front().secure >= 0;
  for (const auto& n : ControlMetrics::names()) header.push_back(n);
  if (success) header.push_back("success");
  if (secure) header.push_back("secure");
  CsvWriter csv(header);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SimulateResult& r = runs[i];
    csv.add(labels[i]).add(r.total_reward).add(r.steps).add(static_cast<long>(r.terminated));
    csv.add(r.failure);
    for (double v : r.metrics.values()) std::isnan(v) ? csv.add(std::string()) : csv.add(v);
    if (success) csv.add(static_cast<long>(r.success));
    if (secure) csv.add(static_cast<long>(r.secure));
    csv.end_row();
  }
  return csv.text();
}

}  // namespace rlx
