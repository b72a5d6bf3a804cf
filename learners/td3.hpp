#pragma once
// TD3 (Fujimoto, van Hoof & Meger 2018, "Addressing Function Approximation Error in
// Actor-Critic Methods") as Stable-Baselines3 implements it, and the deterministic
// actor-critic it generalises: SB3's DDPG is this learner with one critic, policy_delay 1 and
// no target policy smoothing (learners/ddpg.cpp builds it that way).
#include <memory>
#include <string>
#include <vector>

#include "core/learn/learner.hpp"
#include "core/nn/loss.hpp"
#include "learners/off_policy_common.hpp"

namespace rlx {

// DDPG's hyperparameters, which TD3 extends: the common off-policy ones plus separate actor /
// critic sizes and step sizes ([] and 0 fall back to hidden and learning_rate) and the critic
// regression loss.
struct DdpgConfig {
  offp::CommonConfig common;
  std::vector<int> actor_hidden;      // hidden sizes of the actor (tanh output)
  std::vector<int> critic_hidden;     // hidden sizes of each Q(s, a) network (linear output)
  double actor_learning_rate = 0.0;   // 0 = common.learning_rate
  double critic_learning_rate = 0.0;  // 0 = common.learning_rate
  nn::Loss critic_loss = nn::Loss::kMse;
};

struct Td3Config {
  DdpgConfig ac;
  int n_critics = 2;                 // clipped double Q (TD3 eq. 10) with 2, plain DDPG with 1
  long policy_delay = 2;             // actor and target updates every policy_delay critic updates
  double target_policy_noise = 0.2;  // target policy smoothing (TD3 eq. 14) std; 0 = off
  double target_noise_clip = 0.5;    // |smoothing noise| <= c
};

// DDPG's options (the common ones, then actor_hidden, critic_hidden, actor_learning_rate,
// critic_learning_rate, critic_loss) with SB3's DDPG / TD3 defaults (learning_rate 1e-3,
// hidden [400, 300]); `owner` names the learner in messages.
Schema<DdpgConfig> ddpg_schema(const std::string& owner);
// ddpg_schema() plus n_critics, policy_delay, target_policy_noise, target_noise_clip.
Schema<Td3Config> td3_schema();

// The learner named `name` ("td3", "ddpg") with cfg.ac.common already resolved.
std::unique_ptr<Learner> make_td3_learner(const std::string& name, const Td3Config& cfg,
                                          const LearnerContext& ctx, Rng& rng);

}  // namespace rlx
