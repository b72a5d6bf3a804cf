#pragma once
// Synchronous advantage actor-critic (Mnih et al. 2016) as Stable-Baselines3 A2C: n_steps x
// n_envs rollouts, GAE(lambda = 1), one gradient step per rollout on
// pg + ent_coef (-H) + vf_coef mse, RMSprop (PyTorch semantics).
// Seed 002's Algorithm 3 is the learner a2c_meur (learners/a2c_meur.hpp).
#include <memory>
#include <string>
#include <vector>

#include "core/learn/learner.hpp"
#include "core/nn/mlp.hpp"
#include "core/nn/optim.hpp"
#include "learners/actor_critic_learner.hpp"
#include "learners/gaussian_policy.hpp"
#include "learners/rmsprop.hpp"

namespace rlx {

// The options of `learner: {type: a2c}` (SB3 A2C's defaults); a2c_schema() lists them.
struct A2cConfig {
  double learning_rate = 7e-4;
  int n_steps = 5;
  double gamma = 0.99, gae_lambda = 1.0;
  double ent_coef = 0.0, vf_coef = 0.5, max_grad_norm = 0.5;
  bool use_rms_prop = true;
  double rms_prop_eps = 1e-5;
  bool normalize_advantage = false;
  NetworkOptions net;
};
const Schema<A2cConfig>& a2c_schema();

class A2c final : public ActorCriticLearner {
 public:
  A2c(const A2cConfig& cfg, const OnPolicyConfig& net, Rng& rng);

  bool update(Rng& rng, LearnerMetrics& metrics) override;
  void visit_state(StateVisitor& v) override;
  std::string name() const override { return "a2c"; }

 private:
  void step_optimisers();

  A2cConfig cfg_;
  ActorCriticOptimisers<RmsProp> rms_;
  ActorCriticOptimisers<nn::Adam<float>> adam_;
  std::int64_t n_updates_ = 0;
  std::vector<int> order_;
  Eigen::VectorXf dlogp_, dvalue_;
};

}  // namespace rlx
