#pragma once
// What PPO and A2C share (SB3 ActorCriticPolicy with a DiagGaussianDistribution, plus
// OnPolicyAlgorithm.collect_rollouts), as one value type so each learner's file holds only
// its loss:
//   actor  mu = MLP_pi(s)          (separate network, SB3's default net_arch for PPO/A2C)
//   critic V  = MLP_vf(s)
//   pi(a|s) = N(mu, diag(exp(log_std)^2)), log_std a free parameter vector (init 0)
//   log pi = sum_j [-(a_j - mu_j)^2 / (2 sigma_j^2) - log sigma_j - log(2 pi) / 2]
//   entropy = sum_j [log sigma_j + (1 + log(2 pi)) / 2]
// act() samples a ~ pi, stores the UNCLIPPED sample (its log-prob is what the ratio uses)
// and returns clip(a, -1, 1) for the env, as SB3 does for Box actions.
// observe() adds SB3's time-limit bootstrap r += gamma V(final_obs) for truncated episodes,
// and when the rollout is full computes GAE (core/learn/rollout_buffer.hpp).
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/config/schema.hpp"
#include "core/learn/learner.hpp"
#include "core/learn/policy_graph.hpp"
#include "core/learn/rollout_buffer.hpp"
#include "core/learn/running_mean_std.hpp"
#include "core/nn/mlp.hpp"
#include "core/nn/optim.hpp"

namespace rlx {

// torch.nn.init.orthogonal_: a (semi-)orthogonal matrix from the QR decomposition of a
// standard normal one, signs fixed by diag(R), times gain.
void orthogonal_init(Eigen::Ref<Eigen::MatrixXf> w, float gain, Rng& rng);

// init "orthogonal": SB3's ortho_init (hidden layers gain sqrt(2), output layer
// `output_gain`, biases 0); any other name is an nn initialiser (core/nn/init.hpp).
void init_network(nn::Mlp<float>& net, const std::string& init, float output_gain, Rng& rng);
// The valid `init` words, for specs and messages.
std::string on_policy_init_names();

// "none" -> nullopt, else a positive number; ConfigError("learner.<key>") otherwise.
std::optional<double> none_or_number(const std::string& text, const std::string& key);

// Fisher-Yates shuffle of 0..n-1 into idx (np.random.permutation), from the caller's rng.
void random_permutation(std::vector<int>& idx, int n, Rng& rng);

// The activation words of core/nn as choices of a schema option.
std::vector<std::pair<std::string, nn::Activation>> activation_choices();
// "orthogonal" and the nn initialisers.
std::vector<std::string> on_policy_init_choices();

// The networks' shape: the options of the actor-critic learners (ppo, a2c, a2c_meur).
struct NetShape {
  std::vector<int> hidden{64, 64};
  nn::Activation activation = nn::Activation::kTanh;
  std::string init = "orthogonal";
};
Schema<NetShape> net_shape_schema();

// What PPO and A2C share: the shape, the initial log_std and SB3 VecNormalize's options.
struct NetworkOptions {
  NetShape shape;
  double log_std_init = 0.0;
  bool normalize_obs = false, normalize_reward = false;
  double clip_obs = 10.0;
};
Schema<NetworkOptions> network_schema();

struct OnPolicyConfig {
  int obs_dim = 0, act_dim = 0, n_envs = 1, n_steps = 2048;
  std::vector<int> hidden{64, 64};
  nn::Activation activation = nn::Activation::kTanh;
  std::string init = "orthogonal";
  float log_std_init = 0.0f;
  float gamma = 0.99f, gae_lambda = 0.95f;
  bool normalize_obs = false, normalize_reward = false;
  double clip_obs = 10.0;
};
// The network part of an OnPolicyConfig from the options and the context (continuous
// actions; ConfigError("learner.type") otherwise). n_steps, gamma and gae_lambda are the
// learner's to set.
OnPolicyConfig on_policy_config(const NetworkOptions& net, const LearnerContext& ctx);

class GaussianActorCritic {
 public:
  GaussianActorCritic() = default;
  GaussianActorCritic(const OnPolicyConfig& cfg, Rng& rng);

  const OnPolicyConfig& config() const { return cfg_; }

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions);
  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions);
  // act_greedy as data: the observation normalisation (when on), the actor, clip to [-1, 1].
  PolicyGraph greedy_graph() const;
  // Stores the transition whose action the last act() chose. Returns true when the rollout
  // is full; GAE has then been computed into `buffer`.
  bool observe(const TransitionBatch& batch);

  // --- training on a minibatch of buffer columns (SB3 policy.evaluate_actions) ---
  // Copies the columns idx[0..count) of the buffer into the mb_* matrices.
  void gather(const int* idx, int count);
  // Forward pass over the gathered minibatch: fills mb_logp and mb_values, keeping tapes.
  void evaluate_minibatch();
  // Back-propagates dL/dlog_prob and dL/dvalue (count entries each) and a constant
  // dL/dlog_std_j (from the entropy term) into actor / critic / log_std gradients.
  void backward_minibatch(const Eigen::Ref<const Eigen::VectorXf>& dlogp,
                          const Eigen::Ref<const Eigen::VectorXf>& dvalue, float dlogstd);
  void zero_grad();
  // Entropy of pi (state independent here).
  float entropy() const;
  // Every trainable vector, for a global grad-norm clip.
  float clip_grad_norm(float max_norm);

  // `<prefix>actor.*`, `<prefix>critic.*`, `<prefix>log_std`, `<prefix>rollout.*`,
  // `<prefix>obs_rms.*`, `<prefix>reward_norm.*`.
  void visit_state(StateVisitor& v, const std::string& prefix);

  nn::Mlp<float> actor, critic;
  Eigen::VectorXf log_std, log_std_grad;
  RolloutBuffer buffer;
  RunningMeanStd obs_rms;
  RewardNormalizer reward_norm;

  // Minibatch (batch_size columns at most; count = mb_count).
  int mb_count = 0;
  Eigen::MatrixXf mb_obs, mb_actions;
  Eigen::VectorXf mb_old_logp, mb_adv, mb_returns, mb_old_values, mb_logp, mb_values;

 private:
  void prepare_obs(const Eigen::MatrixXf& obs, Eigen::MatrixXf& out) const;
  void values_of(const Eigen::MatrixXf& obs_norm, Eigen::Ref<Eigen::VectorXf> out);

  OnPolicyConfig cfg_;
  nn::Mlp<float>::Workspace ws_actor_, ws_critic_;
  nn::Mlp<float>::Tape tape_actor_, tape_critic_;
  // The last act(): normalised obs, unclipped sample, its log-prob and V(s).
  Eigen::MatrixXf pending_obs_, pending_actions_, next_obs_norm_, greedy_obs_;
  Eigen::VectorXf pending_logp_, pending_values_, rewards_, next_values_;
  std::vector<std::uint8_t> ended_;
  bool has_pending_ = false;
  Eigen::MatrixXf dmu_;  // act_dim x batch
  Eigen::MatrixXf dv_;   // 1 x batch
};

}  // namespace rlx
