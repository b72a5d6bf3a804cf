#pragma once
// Proximal Policy Optimization (Schulman et al. 2017, clipped surrogate objective, eq. 7),
// following Stable-Baselines3 PPO (defaults, separate actor and critic MLPs, state-
// independent log_std, per-minibatch advantage normalisation, global grad-norm clip).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/learn/learner.hpp"
#include "core/nn/optim.hpp"
#include "learners/actor_critic_learner.hpp"
#include "learners/gaussian_policy.hpp"

namespace rlx {

// The options of `learner: {type: ppo}` (SB3 PPO's defaults); ppo_schema() lists them.
struct PpoConfig {
  double learning_rate = 3e-4;
  int n_steps = 2048, batch_size = 64, n_epochs = 10;
  double gamma = 0.99, gae_lambda = 0.95;
  double clip_range = 0.2;
  std::string clip_range_vf = "none";  // a number or none
  bool normalize_advantage = true;
  double ent_coef = 0.0, vf_coef = 0.5, max_grad_norm = 0.5;
  std::string target_kl = "none";  // a number or none
  NetworkOptions net;
  // clip_range_vf and target_kl as numbers, resolved by the factory.
  std::optional<double> clip_range_vf_value, target_kl_value;
};
const Schema<PpoConfig>& ppo_schema();

class Ppo final : public ActorCriticLearner {
 public:
  Ppo(const PpoConfig& cfg, const OnPolicyConfig& net, Rng& rng);

  bool update(Rng& rng, LearnerMetrics& metrics) override;
  void visit_state(StateVisitor& v) override;
  std::string name() const override { return "ppo"; }

 private:
  struct Sums {
    double pg = 0, vf = 0, kl = 0, clipfrac = 0, grad_norm = 0;
    long minibatches = 0;
  };
  bool minibatch_step(const int* idx, int n, Sums& sums);

  PpoConfig cfg_;
  ActorCriticOptimisers<nn::Adam<float>> adam_;
  std::int64_t n_updates_ = 0;
  std::vector<int> perm_;
  Eigen::VectorXf dlogp_, dvalue_;
};

}  // namespace rlx
