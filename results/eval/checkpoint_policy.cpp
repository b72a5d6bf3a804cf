#include "results/eval/checkpoint_policy.hpp"

#include "core/config/names.hpp"
#include "core/io/safetensors.hpp"
#include "results/checkpoint/checkpoint_format.hpp"
#include "results/checkpoint/checkpoint_path.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/build_env.hpp"

namespace rlx {

CheckpointPolicy::CheckpointPolicy(const std::string& given, const Env& env) {
  const std::string path = checkpoint_file(given);  // a trial directory's, too
  const TensorStore store = load_safetensors(path);
  const Scenario trained = stored_scenario(store, path, {});
  auto trained_env = make_env(trained);
  // The learner reads the env only for its shape; it must match the env it will drive.
  if (trained_env->obs_names() != env.obs_names() || trained_env->act_dim() != env.act_dim() ||
      trained_env->n_discrete_actions() != env.n_discrete_actions())
    throw ScenarioError(
        "--policy " + path + ": trained on observations [" + join_names(trained_env->obs_names()) +
        "] with " + std::to_string(trained_env->act_dim()) + " input(s); this scenario observes [" +
        join_names(env.obs_names()) + "] with " + std::to_string(env.act_dim()) + " input(s)");
  Rng init_rng(0);
  learner_ = make_learner(trained, *trained_env, 1, init_rng);
  try {
    learner_->load(store);
  } catch (const std::exception& e) {  // any load failure names the tensor
    throw CheckpointError("'" + path + "': " + e.what());
  }
  learner_->begin_greedy_episode();  // simulate runs one episode from the start
  learner_name_ = trained.learner.type;
  const bool discrete = env.n_discrete_actions() > 0;
  obs_.resize(env.obs_dim(), 1);
  action_.resize(discrete ? 1 : env.act_dim(), 1);
}

CheckpointPolicy::~CheckpointPolicy() = default;

void CheckpointPolicy::input(const Env& env, const std::vector<double>& obs, bool stochastic,
                             Rng& rng, double* u) {
  for (int i = 0; i < env.obs_dim(); ++i)
    obs_(i, 0) = static_cast<float>(obs[static_cast<std::size_t>(i)]);
  if (stochastic)
    learner_->act(obs_, rng, action_);
  else
    learner_->act_greedy(obs_, action_);
  if (env.n_discrete_actions() > 0) {
    const auto& set = env.config().actions.at(static_cast<std::size_t>(action_(0, 0)));
    std::copy(set.begin(), set.end(), u);
    return;
  }
  action_d_.resize(static_cast<std::size_t>(env.act_dim()));
  for (int i = 0; i < env.act_dim(); ++i) action_d_[static_cast<std::size_t>(i)] = action_(i, 0);
  env.action_to_input(action_d_.data(), u);
}

}  // namespace rlx
