#pragma once
// What A2C and PPO share: a GaussianActorCritic that acts, collects the rollout and describes
// the greedy policy; the learners differ only in how they update from a full rollout.
#include <optional>
#include <string>

#include "core/learn/learner.hpp"
#include "core/nn/mlp_store.hpp"
#include "core/nn/optim.hpp"
#include "learners/gaussian_policy.hpp"
#include "learners/rmsprop.hpp"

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

// One optimiser (nn::Adam<float> or RmsProp) per trainable vector of a GaussianActorCritic:
// torch's optimisers are element-wise, so this equals one optimiser over all three.
template <class Opt>
struct ActorCriticOptimisers {
  Opt actor, critic, log_std;

  ActorCriticOptimisers() = default;
  template <class Config>
  ActorCriticOptimisers(const GaussianActorCritic& ac, const Config& c)
      : actor(ac.actor.num_params(), c),
        critic(ac.critic.num_params(), c),
        log_std(ac.log_std.size(), c) {}

  // One step of each on the gradients in `ac`.
  void step(GaussianActorCritic& ac) {
    actor.step(ac.actor.params(), ac.actor.grad());
    critic.step(ac.critic.params(), ac.critic.grad());
    log_std.step(ac.log_std, ac.log_std_grad);
  }
  // `<prefix>.actor`, `<prefix>.critic`, `<prefix>.log_std`.
  void visit_state(StateVisitor& v, const std::string& prefix) {
    visit_one(v, prefix + ".actor", actor);
    visit_one(v, prefix + ".critic", critic);
    visit_one(v, prefix + ".log_std", log_std);
  }

 private:
  static void visit_one(StateVisitor& v, const std::string& name, nn::Adam<float>& o) {
    visit_adam(v, name, o);
  }
  static void visit_one(StateVisitor& v, const std::string& name, RmsProp& o) {
    o.visit_state(v, name);
  }
};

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
