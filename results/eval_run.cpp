#include "results/eval_run.hpp"

#include <cmath>

#include "core/io/safetensors.hpp"
#include "results/csv.hpp"
#include "results/train_run.hpp"
#include "scenarios/build_env.hpp"

namespace rlx {

EvalOutcome evaluate_checkpoint(const std::string& checkpoint, const EvalOptions& opt) {
  const TensorStore store = load_safetensors(checkpoint);
  const auto it = store.metadata().find("rlx.scenario");
  if (it == store.metadata().end())
    throw CheckpointError("'" + checkpoint +
                          "' has no rlx.scenario metadata: not an rlx checkpoint");
  const Scenario s =
      load_scenario_text(it->second, checkpoint + " (stored scenario)", opt.overrides);
  auto env = make_env(s);
  Rng init_rng(0);
  auto learner = make_learner(s, *env, s.train.n_envs, init_rng);
  try {
    learner->load(store);
  } catch (const std::runtime_error& e) {
    throw CheckpointError("'" + checkpoint + "': " + e.what());
  }

  EvalOutcome out;
  out.scenario_name = s.name;
  out.learner = s.learner.type;
  if (const auto st = store.metadata().find("rlx.step"); st != store.metadata().end())
    out.trained_steps = std::atol(st->second.c_str());
  out.has_error = env->has_error();
  CsvWriter csv({"episode", "return", "length", "success", "final_error"});
  Rng rng(opt.seed);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim()));
  std::vector<double> act(static_cast<std::size_t>(env->act_dim()));
  const bool discrete = env->n_discrete_actions() > 0;
  Eigen::MatrixXf o(env->obs_dim(), 1), a(discrete ? 1 : env->act_dim(), 1);
  double sum = 0, sum_sq = 0, err_sum = 0;
  int successes = 0;
  for (int e = 0; e < opt.episodes; ++e) {
    env->reset(rng, obs.data());
    double ret = 0;
    for (;;) {
      for (int i = 0; i < env->obs_dim(); ++i)
        o(i, 0) = static_cast<float>(obs[static_cast<std::size_t>(i)]);
      learner->act_greedy(o, a);
      StepResult r;
      if (discrete) {
        r = env->step_discrete(static_cast<int>(a(0, 0)), rng, obs.data());
      } else {
        for (int i = 0; i < env->act_dim(); ++i) act[static_cast<std::size_t>(i)] = a(i, 0);
        r = env->step(act.data(), rng, obs.data());
      }
      ret += r.reward;
      if (r.done()) break;
    }
    const bool success = env->success();
    const double err = env->has_error() ? env->error() : 0.0;
    csv.add(static_cast<long>(e + 1)).add(ret).add(static_cast<long>(env->steps()));
    env->has_success() ? csv.add(static_cast<long>(success)) : csv.add(std::string());
    env->has_error() ? csv.add(err) : csv.add(std::string());
    csv.end_row();
    sum += ret;
    sum_sq += ret * ret;
    err_sum += err;
    successes += success;
  }
  out.episodes = opt.episodes;
  out.mean_return = sum / opt.episodes;
  out.std_return =
      std::sqrt(std::max(0.0, sum_sq / opt.episodes - out.mean_return * out.mean_return));
  out.success_rate = env->has_success() ? static_cast<double>(successes) / opt.episodes : -1.0;
  out.mean_final_error = err_sum / opt.episodes;
  out.csv = csv.text();
  return out;
}

}  // namespace rlx
