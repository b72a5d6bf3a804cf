#pragma once
// What A2C and PPO share: a GaussianActorCritic that acts, collects the rollout and describes
// the greedy policy; the learners differ only in how they update from a full rollout.
#include <optional>

#include "core/learn/learner.hpp"
#include "learners/gaussian_policy.hpp"

namespace rlx {

// The rollout and networks of an A2C or PPO config C: its network options with its n_steps,
// gamma and gae_lambda.
template <class C>
OnPolicyConfig rollout_config(const C& c, const LearnerContext& ctx) {
  OnPolicyConfig net = on_policy_config(c.net, ctx);
  net.n_steps = c.n_steps;
  net.gamma = static_cast<float>(c.gamma);
  net.gae_lambda = static_cast<float>(c.gae_lambda);
  return net;
}

// ent_coef, vf_coef, max_grad_norm: the weights of SB3's actor-critic loss
// pg + ent_coef (-H) + vf_coef mse and its gradient clip, for a config C with those members.
template <class C>
void loss_weight_options(Schema<C>& t) {
  t.number("ent_coef", &C::ent_coef, "", "entropy bonus coefficient", -1e6, 1e6);
  t.number("vf_coef", &C::vf_coef, "", "value loss coefficient", 0, 1e6);
  t.number("max_grad_norm", &C::max_grad_norm, "", "global gradient norm clip", 1e-12, 1e12);
}

class ActorCriticLearner : public Learner {
 public:
  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    ac_.act(obs, rng, actions);
  }
  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    ac_.act_greedy(obs, actions);
  }
  void observe(const TransitionBatch& batch) override { ready_ = ac_.observe(batch); }
  std::optional<PolicyGraph> policy_graph() const override { return ac_.greedy_graph(); }

  const GaussianActorCritic& policy() const { return ac_; }

 protected:
  // The initial weights are drawn from `rng`.
  ActorCriticLearner(const OnPolicyConfig& net, Rng& rng) : ac_(net, rng) {}

  GaussianActorCritic ac_;
  bool ready_ = false;  // the rollout is full: update() learns from it
};

}  // namespace rlx
