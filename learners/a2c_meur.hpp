#pragma once
// a2c_meur: Algorithm 3 of seed 002 (MEUR thesis, section 3.2): one-step TD actor-critic from
// a replay memory with a Gaussian policy network that outputs mean and standard deviation, a
// value network V and a TARGET value network V' (copied from V every target_update_interval
// training steps), tanh-bounded action.
//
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
// Choices the thesis leaves open (documented in `rlx list learners a2c_meur`): the actor's
// outputs are [mu_raw; sigma_raw], mu = tanh(mu_raw) ("the policy network's output is bound
// to the maximum torque", 002 section 4.3), sigma = min_std + (max_std - min_std)
// sigmoid(sigma_raw); the sample u is clipped to the torque limit and its log-prob is that of the
// unclipped u (as SB3). Bounding mu and sigma is what keeps -log pi(u) delta bounded on replayed
// actions: with an unbounded mean or sigma the actor loss of line 15 diverges over 100 epochs.
// Keras' 0.3 validation split is not reproduced (every selected sample trains).
// Three options of ours, off by default (docs/reproductions.md, "002 Tables 4.13 to 4.20",
// has what they changed; none made the thesis's settings learn):
//   target_kl: the actor stops its epochs of a training step once a minibatch's mean
//     KL(pi_before || pi) exceeds 1.5 target_kl (SB3 PPO's rule); the critic goes on. Line
//     15's loss has no minimum in mu where E[delta | s] = 0, so nothing else limits how far
//     100 epochs move the policy.
//   importance_clip c: line 15's loss on a replayed experience is weighted by
//     rho = min(c, pi(u | s) / b(u | s)) (held fixed), b the policy that acted, whose
//     log-density the memory then keeps (ACER's truncated importance weight): replayed
//     actions of older, wider policies otherwise weigh more as sigma shrinks (|z| grows).
//   actor_learning_rate: the actor's own Adam step. At the thesis's 0.05 the tanh mean
//     saturates within the first training steps (|mu| = 1, gradient 1 - mu^2 = 0).
//   linear_mean: mu is the raw output (002 section 4.3: "a linear activation function is used
//     for the output layer"), and only the applied action is clipped to the torque limit;
//     the gradient of -log pi in mu then never vanishes, and nothing bounds mu.
// Greedy action: mu.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/config/schema.hpp"
#include "core/learn/learner.hpp"
#include "core/learn/replay_buffer.hpp"
#include "core/nn/mlp.hpp"
#include "core/nn/optim.hpp"
#include "learners/gaussian_policy.hpp"

namespace rlx {

// The options of `learner: {type: a2c_meur}`; a2c_meur_schema() lists them.
struct A2cMeurConfig {
  NetShape net;
  double learning_rate = 7e-4, gamma = 0.99;
  int buffer_size = 100000, train_samples = 1000, batch_size = 100, n_epochs = 100;
  int target_update_interval = 1;
  double min_std = 0.05, max_std = 1.0;
  double target_kl = 0;            // 0: off (Algorithm 3 as printed)
  double actor_learning_rate = 0;  // 0: learning_rate
  double importance_clip = 0;      // 0: off (Algorithm 3 as printed)
  bool linear_mean = false;        // mean = the raw output, the action clipped (else tanh)
  // From the LearnerContext (set by the factory).
  int obs_dim = 0, act_dim = 0, n_envs = 1;
};
const Schema<A2cMeurConfig>& a2c_meur_schema();

class A2cMeur final : public Learner {
 public:
  A2cMeur(const A2cMeurConfig& cfg, Rng& rng);

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override;
  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override;
  void observe(const TransitionBatch& batch) override;
  bool update(Rng& rng, LearnerMetrics& metrics) override;
  void visit_state(StateVisitor& v) override;
  std::string name() const override { return "a2c_meur"; }
  std::optional<PolicyGraph> policy_graph() const override;

 private:
  struct Losses {
    double critic = 0, actor = 0, mean_std = 0, kl = 0, actor_epochs = 0;
  };
  void train_step(Rng& rng, Losses& out);
  // The policy's (mu, sigma) on the selected experiences before this training step's epochs.
  void snapshot_policy();
  // One minibatch (the gathered columns of batch_, positions `start` of order_ in the
  // selection): critic step, then the actor step unless the KL rule has stopped the actor.
  // Returns the minibatch's mean KL(pi_before || pi) before its actor step.
  double train_minibatch(int start, bool actor_on, Losses& sum);
  void visit_memory(StateVisitor& v);
  // The policy mean of a raw output: tanh(raw), or raw itself with linear_mean.
  float mean_of(float raw) const { return cfg_.linear_mean ? raw : std::tanh(raw); }
  // min(importance_clip, pi(u | s) / b(u | s)) of column k of batch_, out the actor's output.
  float importance_weight(const Eigen::MatrixXf& out, int k) const;

  A2cMeurConfig cfg_;
  nn::Mlp<float> actor_, critic_, target_;
  nn::Adam<float> opt_actor_, opt_critic_;
  ReplayBuffer memory_;  // D: a ring of buffer_size transitions (actions = the samples u)
  std::int64_t pending_episodes_ = 0, train_steps_ = 0;
  // Per-step scratch.
  Eigen::MatrixXf pending_u_;
  Eigen::VectorXf pending_logp_;    // log b(u | s) of the pending actions, one per env
  Eigen::VectorXf behaviour_logp_;  // per memory slot, kept when importance_clip > 0
  bool has_pending_ = false;
  nn::Mlp<float>::Workspace ws_;
  nn::Mlp<float>::Tape tape_actor_, tape_critic_;
  std::vector<int> selected_, order_;
  std::vector<long> indices_;
  ReplaySample batch_;
  Eigen::MatrixXf dout_actor_, dv_;
  Eigen::VectorXf delta_;
  ReplaySample snapshot_batch_;         // the selected experiences, for snapshot_policy()
  Eigen::MatrixXf old_mu_, old_sigma_;  // act_dim x n_sel: the policy before the epochs
};

}  // namespace rlx
