#pragma once
// Advantage actor-critic in two variants (hyperparameter `variant`):
//  sb3  (default) synchronous A2C (Mnih et al. 2016) as Stable-Baselines3 A2C: n_steps x
//       n_envs rollouts, GAE(lambda = 1), one gradient step per rollout on
//       pg + ent_coef (-H) + vf_coef mse, RMSprop (PyTorch semantics).
//  meur Algorithm 3 of seed 002 (MEUR thesis, section 3.2): one-step TD actor-critic from a
//       replay memory with a Gaussian policy network that outputs mean and standard
//       deviation, a value network V and a TARGET value network V' (copied from V every
//       target_update_interval training steps), tanh-bounded action. See A2cMeur below.
#include <memory>
#include <vector>

#include "core/learn/learner.hpp"
#include "core/nn/mlp.hpp"
#include "core/nn/optim.hpp"
#include "learners/gaussian_policy.hpp"
#include "learners/registry.hpp"
#include "learners/rmsprop.hpp"

namespace rlx {

struct A2cConfig {
  double learning_rate = 7e-4;
  double ent_coef = 0.0, vf_coef = 0.5, max_grad_norm = 0.5;
  bool use_rms_prop = true;
  double rms_prop_eps = 1e-5;
  bool normalize_advantage = false;
};

class A2c final : public Learner {
 public:
  A2c(const A2cConfig& cfg, const OnPolicyConfig& net, Rng& rng);

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    ac_.act(obs, rng, actions);
  }
  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    ac_.act_greedy(obs, actions);
  }
  void observe(const TransitionBatch& batch) override { ready_ = ac_.observe(batch); }
  bool update(Rng& rng, LearnerMetrics& metrics) override;
  void save(TensorStore& out) const override;
  void load(const TensorStore& in) override;
  std::string name() const override { return "a2c"; }

 private:
  void step_optimisers();

  A2cConfig cfg_;
  GaussianActorCritic ac_;
  // One optimiser per trainable vector: torch's optimisers are element-wise, so this equals
  // one optimiser over all parameters.
  RmsProp rms_actor_, rms_critic_, rms_log_std_;
  nn::Adam<float> adam_actor_, adam_critic_, adam_log_std_;
  bool ready_ = false;
  std::int64_t n_updates_ = 0;
  std::vector<int> order_;
  Eigen::VectorXf dlogp_, dvalue_;
};

// --- variant meur: seed 002, Algorithm 3 ---------------------------------------------------
// Per env step: u ~ N(mu(s), sigma(s)), a = clip(u, -1, 1); (s, u, r, s', terminal) goes to the
// replay memory D (line 8). After every finished episode (line 11), one TRAINING STEP:
//   select train_samples experiences of D at random (002 section 4.3: "1000 experiences"),
//   then n_epochs passes over them in shuffled minibatches of batch_size (Keras fit), each:
//     V*(s)  = r + gamma V'(s')          (line 13; r alone when s' is terminal, the
//                                          time-limit end bootstraps)
//     delta  = V*(s) - V(s)              (line 14)
//     critic: minimise mean(delta^2)     (line 14, mse as Keras)
//     actor:  minimise mean(-log pi(u | mu(s), sigma(s)) delta), delta held fixed (line 15)
//   both with Adam(learning_rate).
// Every target_update_interval training steps, V' <- V (lines 17-18).
// Choices the thesis leaves open (documented in `rlx list learners a2c`): the actor's
// outputs are [mu_raw; sigma_raw], mu = tanh(mu_raw) ("the policy network's output is bound
// to the maximum torque", 002 section 4.3), sigma = min_std + (max_std - min_std)
// sigmoid(sigma_raw); the sample u is clipped to the torque limit and its log-prob is that of the
// unclipped u (as SB3). Bounding mu and sigma is what keeps -log pi(u) delta bounded on replayed
// actions: with an unbounded mean or sigma the actor loss of line 15 diverges over 100 epochs.
// Keras' 0.3 validation split is not reproduced (every selected sample trains).
// Greedy action: mu.
struct A2cMeurConfig {
  int obs_dim = 0, act_dim = 0, n_envs = 1;
  std::vector<int> hidden{64, 64};
  nn::Activation activation = nn::Activation::kTanh;
  std::string init = "orthogonal";
  double learning_rate = 7e-4, gamma = 0.99;
  int buffer_size = 100000, train_samples = 1000, batch_size = 100, n_epochs = 100;
  int target_update_interval = 1;
  double min_std = 0.05, max_std = 1.0;
};

class A2cMeur final : public Learner {
 public:
  A2cMeur(const A2cMeurConfig& cfg, Rng& rng);

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override;
  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override;
  void observe(const TransitionBatch& batch) override;
  bool update(Rng& rng, LearnerMetrics& metrics) override;
  void save(TensorStore& out) const override;
  void load(const TensorStore& in) override;
  std::string name() const override { return "a2c"; }

 private:
  void train_step(Rng& rng, double& critic_loss, double& actor_loss, double& mean_std);

  A2cMeurConfig cfg_;
  nn::Mlp<float> actor_, critic_, target_;
  nn::Adam<float> opt_actor_, opt_critic_;
  // Replay memory D: a ring of buffer_size transitions.
  Eigen::MatrixXf mem_obs_, mem_next_obs_, mem_u_;
  Eigen::VectorXf mem_reward_;
  std::vector<std::uint8_t> mem_terminal_;
  std::int64_t mem_pos_ = 0, mem_size_ = 0;
  std::int64_t pending_episodes_ = 0, train_steps_ = 0;
  // Per-step scratch.
  Eigen::MatrixXf pending_u_;
  bool has_pending_ = false;
  nn::Mlp<float>::Workspace ws_;
  nn::Mlp<float>::Tape tape_actor_, tape_critic_;
  std::vector<int> selected_, order_;
  Eigen::MatrixXf mb_obs_, mb_next_obs_, mb_u_, dout_actor_, dv_;
  Eigen::VectorXf mb_reward_, mb_not_terminal_;
};

}  // namespace rlx
