#pragma once
// What A2C and PPO share: a GaussianActorCritic that acts, collects the rollout and describes
// the greedy policy; the learners differ only in how they update from a full rollout.
#include <optional>

#include "core/learn/learner.hpp"
#include "learners/gaussian_policy.hpp"

namespace rlx {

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
