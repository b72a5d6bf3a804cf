#pragma once
// Deep Q-Network (Mnih et al. 2015, "Human-level control through deep reinforcement
// learning") as Stable-Baselines3's dqn.py implements it, for a discrete action set: an MLP
// Q(s, .) with one output per action, uniform replay, a target network (hard copies every
// target_update_interval env steps when tau = 1, Polyak otherwise), Huber loss, gradient
// norm clipping, epsilon-greedy exploration on a linear (SB3) or per-episode exponential
// (002) schedule; optionally double DQN (van Hasselt, Guez & Silver 2016).
#include <memory>
#include <vector>

#include "core/config/schema.hpp"
#include "core/learn/learner.hpp"
#include "core/nn/activation.hpp"
#include "core/nn/init.hpp"
#include "core/nn/loss.hpp"
#include "learners/tabular.hpp"

namespace rlx {

struct DqnConfig {
  double learning_rate = 1e-4;
  long buffer_size = 1000000;
  long learning_starts = 100;
  int batch_size = 32;
  double tau = 1.0;
  double gamma = 0.99;
  long train_freq = 4;
  long gradient_steps = 1;
  long target_update_interval = 10000;  // env steps (SB3 divides by n_envs)
  double max_grad_norm = 10.0;
  std::vector<int> hidden = {64, 64};
  nn::Activation activation = nn::Activation::kRelu;
  nn::Init init = nn::Init::kDefault;
  nn::Loss loss = nn::Loss::kHuber;
  bool double_q = false;
  tabular::EpsilonSchedule epsilon;  // total_steps comes from the context, not an option
};

// learning_rate, buffer_size, learning_starts, batch_size, tau, gamma, train_freq,
// gradient_steps, target_update_interval, max_grad_norm, hidden, activation, init, loss,
// double_q, then the exploration_* options of the epsilon schedule.
Schema<DqnConfig> dqn_schema();

// cfg.epsilon.total_steps already set (the linear schedule needs it > 0).
std::unique_ptr<Learner> make_dqn_learner(const DqnConfig& cfg, const LearnerContext& ctx,
                                          Rng& rng);

}  // namespace rlx
