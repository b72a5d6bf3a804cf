#include "results/eval/eval_run.hpp"

#include <cmath>

#include "core/io/safetensors.hpp"
#include "core/learn/trainer.hpp"
#include "results/checkpoint/checkpoint_format.hpp"
#include "results/checkpoint/checkpoint_path.hpp"
#include "results/table/csv.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/build_env.hpp"

namespace rlx {

EvalOutcome evaluate_checkpoint(const std::string& path, const EvalOptions& opt) {
  const std::string checkpoint = checkpoint_file(path);  // a trial directory's, too
  const TensorStore store = load_safetensors(checkpoint);
  const Scenario s = stored_scenario(store, checkpoint, opt.overrides);
  auto env = make_env(s);
  Rng init_rng(0);
  auto learner = make_learner(s, *env, s.train.n_envs, init_rng);
  try {
    learner->load(store);
  } catch (const std::exception& e) {  // any load failure names the tensor
    throw CheckpointError("'" + checkpoint + "': " + e.what());
  }

  EvalOutcome out;
  out.scenario_name = s.name;
  out.learner = s.learner.type;
  if (const auto st = store.metadata().find("rlx.step"); st != store.metadata().end())
    out.trained_steps = std::atol(st->second.c_str());
  out.has_error = env->has_error();
  std::vector<std::string> header{"episode", "return",      "length",
                                  "success", "final_error", "steps_to_goal"};
  for (const auto& name : ControlMetrics::names()) header.push_back(name);
  CsvWriter csv(header);
  auto recorder = make_metric_recorder(s, *env);
  out.has_control_error = recorder->has_error();
  Rng rng(opt.seed);
  const auto episodes = run_greedy_episodes(*env, *learner, opt.episodes, rng, recorder.get());
  std::vector<ControlMetrics> control;
  std::vector<double> durations;
  double sum = 0, sum_sq = 0, err_sum = 0, err_sq_sum = 0, len_sum = 0, goal_sum = 0;
  double reached_goal_sum = 0;
  int reached = 0;
  int successes = 0;
  long index = 0;
  for (const GreedyEpisode& ep : episodes) {
    csv.add(++index).add(ep.ret).add(ep.length);
    env->has_success() ? csv.add(static_cast<long>(ep.success)) : csv.add(std::string());
    env->has_error() ? csv.add(ep.final_error) : csv.add(std::string());
    env->has_success() ? csv.add(ep.steps_to_goal) : csv.add(std::string());
    for (double v : ep.control.values()) std::isnan(v) ? csv.add(std::string()) : csv.add(v);
    csv.end_row();
    control.push_back(ep.control);
    durations.push_back(static_cast<double>(ep.length) * env->dt());
    sum += ep.ret;
    sum_sq += ep.ret * ep.ret;
    err_sum += ep.final_error;
    err_sq_sum += ep.final_error * ep.final_error;
    len_sum += static_cast<double>(ep.length);
    goal_sum += static_cast<double>(ep.steps_to_goal);
    successes += ep.success;
    reached += ep.reached_goal;
    if (ep.reached_goal) reached_goal_sum += static_cast<double>(ep.steps_to_goal);
  }
  const double n = opt.episodes;
  out.episodes = opt.episodes;
  out.mean_return = sum / n;
  out.std_return = std::sqrt(std::max(0.0, sum_sq / n - out.mean_return * out.mean_return));
  out.success_rate = env->has_success() ? successes / n : -1.0;
  out.mean_final_error = err_sum / n;
  out.mean_sq_final_error = err_sq_sum / n;
  out.rms_final_error = std::sqrt(out.mean_sq_final_error);
  out.mean_length = len_sum / n;
  out.mean_steps_to_goal = goal_sum / n;
  out.mean_steps_to_goal_reached = reached > 0 ? reached_goal_sum / reached : std::nan("");
  out.control = summarize_control_metrics(control, durations);
  out.csv = csv.text();
  return out;
}

}  // namespace rlx
