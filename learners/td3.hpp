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

struct Td3Config {
  std::string name = "td3";
  offp::CommonConfig common;
  std::vector<int> actor_hidden;   // hidden sizes of the actor (tanh output)
  std::vector<int> critic_hidden;  // hidden sizes of each Q(s, a) network (linear output)
  double actor_lr = 1e-3;
  double critic_lr = 1e-3;
  int n_critics = 2;                 // clipped double Q (TD3 eq. 10) with 2, plain DDPG with 1
  long policy_delay = 2;             // actor and target updates every policy_delay critic updates
  double target_policy_noise = 0.2;  // target policy smoothing (TD3 eq. 14) std; 0 = off
  double target_noise_clip = 0.5;    // |smoothing noise| <= c
  nn::Loss critic_loss = nn::Loss::kMse;
};

std::unique_ptr<Learner> make_td3_learner(const Td3Config& cfg, const LearnerContext& ctx,
                                          Rng& rng);

// Hyperparameters both TD3 and DDPG expose beyond offp::common_params(): actor_hidden,
// critic_hidden, actor_learning_rate, critic_learning_rate, critic_loss.
std::vector<HyperParam> deterministic_ac_params();
// Reads them into cfg (falling back to hidden / learning_rate when unset).
void read_deterministic_ac(const HyperParams& hp, Td3Config& cfg);

}  // namespace rlx
