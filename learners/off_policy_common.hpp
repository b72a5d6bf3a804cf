#pragma once
// Pieces the off-policy actor-critic learners (DDPG, TD3, SAC) share, as free functions and
// value types (DESIGN principle 5): exploration noise processes, the SB3 collection schedule
// (learning_starts, train_freq, gradient_steps), hyperparameter lists with SB3 names, and
// checkpoint helpers for networks and Adam states.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/tensor_store.hpp"
#include "core/learn/learner.hpp"
#include "core/learn/replay_buffer.hpp"
#include "core/nn/init.hpp"
#include "core/nn/mlp.hpp"
#include "core/nn/mlp_store.hpp"
#include "core/nn/optim.hpp"
#include "core/random/rng.hpp"
#include "learners/registry.hpp"

namespace rlx::offp {

// ---- Exploration noise (SB3 stable_baselines3/common/noise.py) ------------------------------
enum class NoiseType { kNone, kNormal, kOrnsteinUhlenbeck };
// "none", "normal", "ornstein_uhlenbeck"; anything else throws ConfigError("learner.noise_type").
NoiseType noise_type_from_name(const std::string& name);

struct NoiseConfig {
  NoiseType type = NoiseType::kNone;
  double mu = 0.0;      // mean (both kinds)
  double sigma = 0.1;   // std of the normal noise / OU volatility
  double theta = 0.15;  // OU mean-reversion rate
  double dt = 1e-2;     // OU time step (SB3 default 1e-2)
};

// One noise process per env (SB3's VectorizedActionNoise), act_dim x n_envs.
//   normal: n ~ N(mu, sigma^2) independently per step (NormalActionNoise)
//   OU:     n_t = n_{t-1} + theta (mu - n_{t-1}) dt + sigma sqrt(dt) N(0, 1)
//           (OrnsteinUhlenbeckActionNoise, Euler-Maruyama), n_0 = 0, reset to 0 at episode end.
class ActionNoise {
 public:
  ActionNoise() = default;
  ActionNoise(const NoiseConfig& cfg, int act_dim, int n_envs);
  bool active() const { return cfg_.type != NoiseType::kNone; }
  // Adds one draw to every column of `actions` (act_dim x n_envs). Allocation-free.
  void add_to(Eigen::MatrixXf& actions, Rng& rng);
  void reset(int env);  // OU state back to 0 for the env whose episode ended
  void save(TensorStore& store, const std::string& prefix) const;
  void load(const TensorStore& store, const std::string& prefix);

 private:
  NoiseConfig cfg_;
  Eigen::MatrixXd state_;  // OU n_{t-1} per env, in double like SB3's numpy arrays
};

// ---- SB3's OffPolicyAlgorithm collection schedule -------------------------------------------
// SB3 learn(): collect train_freq steps per env (num_timesteps counts every env), then, once
// num_timesteps > learning_starts, run gradient_steps updates (-1: as many as transitions
// collected). Actions are uniform in [-1, 1] while num_timesteps < learning_starts.
struct Schedule {
  long learning_starts = 100;
  long train_freq = 1;
  long gradient_steps = 1;
  std::int64_t num_timesteps = 0;  // env steps, all envs together
  std::int64_t n_calls = 0;        // observe() calls (lockstep steps)
  std::int64_t pending = 0;        // gradient steps due at the next update()
  std::int64_t n_updates = 0;      // gradient steps taken

  bool warmup() const { return num_timesteps < learning_starts; }
  // After one lockstep transition of n_envs envs.
  void on_observe(int n_envs);
  void save(TensorStore& store, const std::string& prefix) const;
  void load(const TensorStore& store, const std::string& prefix);
};

// ---- Hyperparameters ------------------------------------------------------------------------
// Defaults that differ between the three learners (SB3's per-algorithm defaults).
// Stores every env's transition of a lockstep batch in the replay buffer, resets the
// exploration noise of the envs whose episode ended and advances the update schedule. Only
// a true terminal state stops the bootstrap; truncation keeps it (SB3
// handle_timeout_termination), next_obs being the final observation.
void store_transitions(const TransitionBatch& b, ReplayBuffer& buffer, ActionNoise& noise,
                       Schedule& sched);

struct ParamDefaults {
  std::string learning_rate;
  std::string hidden;
  std::string learning_starts = "100";
  std::string batch_size = "256";
  std::string tau = "0.005";
  std::string noise_type = "none";
  std::string noise_sigma = "0.1";
};
// buffer_size, learning_starts, batch_size, tau, gamma, train_freq, gradient_steps,
// learning_rate, hidden, activation, init, noise_type, noise_sigma, noise_mu, noise_theta,
// noise_dt.
std::vector<HyperParam> common_params(const ParamDefaults& d);

struct CommonConfig {
  long buffer_size = 1000000;
  long learning_starts = 100;
  int batch_size = 256;
  double tau = 0.005;
  double gamma = 0.99;
  long train_freq = 1;
  long gradient_steps = 1;
  double learning_rate = 3e-4;
  std::vector<int> hidden;
  nn::Activation activation = nn::Activation::kRelu;
  nn::Init init = nn::Init::kDefault;
  NoiseConfig noise;
};
// Reads the common_params() names; noise_dt <= 0 means ctx.dt when the env has one, else 1e-2.
CommonConfig read_common(const HyperParams& hp, const LearnerContext& ctx);
// Throws ConfigError for a context the off-policy learners cannot serve.
void check_context(const std::string& learner, const LearnerContext& ctx);

// {in, hidden..., out}
std::vector<int> layer_sizes(int in, const std::vector<int>& hidden, int out);

// ---- Small helpers --------------------------------------------------------------------------
// Uniform actions in [-1, 1] (SB3 action_space.sample() in the normalised space).
void uniform_actions(Rng& rng, Eigen::MatrixXf& actions);
// Fills the critic input [obs; actions] ((obs_dim + act_dim) x batch) without allocating.
void concat_rows(const Eigen::MatrixXf& top, const Eigen::MatrixXf& bottom, Eigen::MatrixXf& out);

// Networks in checkpoints: core/nn/mlp_store.hpp (per layer, PyTorch layout).
using rlx::load_mlp;
using rlx::save_mlp;
// `<name>.m`, `<name>.v` (flat, parameter layout) and `<name>.step`.
void save_adam(TensorStore& store, const std::string& name, const nn::Adam<float>& opt);
void load_adam(const TensorStore& store, const std::string& name, nn::Adam<float>& opt);

}  // namespace rlx::offp
