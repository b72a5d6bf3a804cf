#pragma once
// REINFORCE (Williams 1992; seed 001 section 2.3.2, eqs. 2.43-2.44): Monte-Carlo policy
// gradient with a Gaussian policy.
//   pi(u|s) = N(mu(s), diag(exp(log_std)^2)), mu an MLP, log_std a state-independent vector
//   (learned, or held at log_std_init); the env gets a = clip(u, -1, 1) or tanh(u).
// Each finished episode gives returns G_k = sum_{j >= k} gamma^(j-k) r_j (the partial return
// R_k(tau) of eq. 2.42; a time-limit end bootstraps G from V(s_N) when a value network
// exists). After episodes_per_update finished episodes, ONE gradient step on
//   J = -(1/N) sum_k log pi(u_k|s_k) [G_k - b(s_k)]            (eq. 2.44, mean over the N steps)
// with the baseline b (hyperparameter `baseline`):
//   value  b = V(s_k), a value network fitted to G_k by vf_steps Adam steps on mean (V - G)^2
//          after the policy step (001: "the obvious choice ... the state value function");
//   mean   b = the mean of G_k over the update's steps (001: "a constant baseline like the
//          mean return over the actual trajectory");
//   none   b = 0 (eq. 2.43).
// The log-prob is that of the unsquashed sample u: for tanh the Jacobian term
// -log(1 - tanh(u)^2) does not depend on the parameters (u is a fixed sample), so the
// gradient is the same; for clip it is SB3's convention. Greedy action: clip(mu) / tanh(mu).
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "core/config/schema.hpp"
#include "core/learn/learner.hpp"
#include "core/learn/policy_graph.hpp"
#include "core/nn/mlp.hpp"
#include "core/nn/optim.hpp"

namespace rlx {

enum class ReinforceBaseline { kNone, kMean, kValue };
enum class ReinforceSquash { kClip, kTanh };

// The options of `learner: {type: reinforce}`; reinforce_schema() lists them.
struct ReinforceConfig {
  double learning_rate = 1e-3;
  double vf_learning_rate = 0.0;  // 0 = learning_rate (resolved by the factory)
  double gamma = 0.99;
  ReinforceBaseline baseline = ReinforceBaseline::kValue;
  int episodes_per_update = 1;
  int vf_steps = 5;
  double log_std_init = 0.0;
  bool learn_log_std = true;
  ReinforceSquash squash = ReinforceSquash::kClip;  // clip to [-1, 1] or tanh
  bool normalize_advantage = false;
  std::vector<int> hidden{64, 64};
  nn::Activation activation = nn::Activation::kTanh;
  std::string init = "orthogonal";  // SB3 ortho_init gains (0.01 policy output, 1 value)
  // From the LearnerContext (set by the factory).
  int obs_dim = 0, act_dim = 0, n_envs = 1;
};
const Schema<ReinforceConfig>& reinforce_schema();

class Reinforce final : public Learner {
 public:
  Reinforce(const ReinforceConfig& cfg, Rng& rng);

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override;
  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override;
  void observe(const TransitionBatch& batch) override;
  bool update(Rng& rng, LearnerMetrics& metrics) override;
  void visit_state(StateVisitor& v) override;
  std::string name() const override { return "reinforce"; }
  std::optional<PolicyGraph> policy_graph() const override;

  const nn::Mlp<float>& actor() const { return actor_; }
  const nn::Mlp<float>& critic() const { return critic_; }
  const Eigen::VectorXf& log_std() const { return log_std_; }
  // dJ/dlog_std of the last update (the actor's own is actor().grad()).
  const Eigen::VectorXf& log_std_grad() const { return log_std_grad_; }
  std::int64_t n_updates() const { return n_updates_; }

 private:
  // Per env: the current episode's obs (obs_dim per step), sample u (act_dim), reward.
  struct Trajectory {
    std::vector<float> obs, u, reward;
  };
  void finish_episode(int env, bool bootstrap, const Eigen::Ref<const Eigen::VectorXf>& last_obs);
  float squash(float u) const;
  void visit_trajectories(StateVisitor& v);

  ReinforceConfig cfg_;
  nn::Mlp<float> actor_, critic_;
  Eigen::VectorXf log_std_, log_std_grad_;
  nn::Adam<float> opt_actor_, opt_log_std_, opt_critic_;
  std::vector<Trajectory> traj_;
  std::vector<double> ep_return_;  // undiscounted, per env, for the metrics
  // Finished episodes waiting for the update: obs, u, G (flattened, column order).
  std::vector<float> batch_obs_, batch_u_, batch_ret_;
  std::vector<double> batch_ep_returns_;
  std::int64_t batch_episodes_ = 0, n_updates_ = 0;
  // Scratch.
  Eigen::MatrixXf pending_u_;
  bool has_pending_ = false;
  nn::Mlp<float>::Workspace ws_;
  nn::Mlp<float>::Tape tape_actor_, tape_critic_;
  Eigen::MatrixXf dmu_, dv_;
  Eigen::VectorXf adv_;
  Eigen::MatrixXf one_obs_;
};

}  // namespace rlx
