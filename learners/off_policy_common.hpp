#pragma once
// Pieces the off-policy actor-critic learners (DDPG, TD3, SAC) share, as free functions and
// value types: exploration noise processes, the SB3 collection schedule (learning_starts,
// train_freq, gradient_steps), the shared hyperparameter schema with SB3 names, and the enum
// choice lists of the network options.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/config/schema.hpp"
#include "core/io/tensor_store.hpp"
#include "core/learn/learner.hpp"
#include "core/learn/replay_buffer.hpp"
#include "core/learn/state_visitor.hpp"
#include "core/nn/activation.hpp"
#include "core/nn/init.hpp"
#include "core/nn/loss.hpp"
#include "core/nn/mlp.hpp"
#include "core/nn/mlp_store.hpp"
#include "core/nn/optim.hpp"
#include "core/random/rng.hpp"
#include "learners/registry.hpp"

namespace rlx::offp {

// ---- Exploration noise (SB3 stable_baselines3/common/noise.py) ------------------------------
enum class NoiseType { kNone, kNormal, kOrnsteinUhlenbeck };

struct NoiseConfig {
  NoiseType type = NoiseType::kNone;
  double sigma = 0.1;   // std of the normal noise / OU volatility
  double mu = 0.0;      // mean (both kinds)
  double theta = 0.15;  // OU mean-reversion rate
  // OU time step; <= 0 until resolve_noise_dt() sets it from the env (an OU process needs > 0).
  double dt = 0.0;
};
// noise_type, noise_sigma, noise_mu, noise_theta, noise_dt.
Schema<NoiseConfig> noise_schema();
// noise_dt <= 0 means the env's control period, or SB3's 1e-2 when the env has none.
double resolve_noise_dt(double dt, const LearnerContext& ctx);

// One noise process per env (SB3's VectorizedActionNoise), act_dim x n_envs.
//   normal: n ~ N(mu, sigma^2) independently per step (NormalActionNoise)
//   OU:     n_t = n_{t-1} + theta (mu - n_{t-1}) dt + sigma sqrt(dt) N(0, 1)
//           (OrnsteinUhlenbeckActionNoise, Euler-Maruyama), n_0 = 0, reset to 0 at episode end.
class ActionNoise {
 public:
  ActionNoise() = default;
  // Throws std::invalid_argument for an OU process with dt <= 0.
  ActionNoise(const NoiseConfig& cfg, int act_dim, int n_envs);
  bool active() const { return cfg_.type != NoiseType::kNone; }
  // Adds one draw to every column of `actions` (act_dim x n_envs). Allocation-free.
  void add_to(Eigen::MatrixXf& actions, Rng& rng);
  void reset(int env);  // OU state back to 0 for the env whose episode ended
  // The OU state as `<prefix>ou_state`, f64 [n_envs, act_dim] (shape-checked on load).
  void visit_state(StateVisitor& v, const std::string& prefix);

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
  // The four counters as `<prefix>num_timesteps`, ... (i64 scalars).
  void visit_state(StateVisitor& v, const std::string& prefix);
};

// Stores every env's transition of a lockstep batch in the replay buffer, resets the
// exploration noise of the envs whose episode ended and advances the update schedule. Only
// a true terminal state stops the bootstrap; truncation keeps it (SB3
// handle_timeout_termination), next_obs being the final observation.
void store_transitions(const TransitionBatch& b, ReplayBuffer& buffer, ActionNoise& noise,
                       Schedule& sched);

// ---- Hyperparameters ------------------------------------------------------------------------
// The enum words of the network options, for Schema::choice (the names core/nn parses).
std::vector<std::pair<std::string, nn::Activation>> activation_words();
std::vector<std::pair<std::string, nn::Init>> init_words();
std::vector<std::pair<std::string, nn::Loss>> loss_words();

// Options every off-policy learner (DQN, SAC, TD3, DDPG) reads under SB3's names, with one doc
// each; C is the learner's config struct, which has members of these names.
// buffer_size, learning_starts, batch_size:
template <class C>
Schema<C>& replay_options(Schema<C>& s) {
  return s
      .integer("buffer_size", &C::buffer_size, "replay buffer capacity [transitions]", 1, 1e9,
               "transitions")
      .integer("learning_starts", &C::learning_starts,
               "env steps of uniform random actions before learning starts", 0, 1e12, "env steps")
      .integer("batch_size", &C::batch_size, "mini-batch size per gradient step", 1, 1e7);
}
// gamma, train_freq, gradient_steps:
template <class C>
Schema<C>& schedule_options(Schema<C>& s) {
  return s.number("gamma", &C::gamma, "", "discount factor", 0, 1)
      .integer("train_freq", &C::train_freq, "update every train_freq env steps (per env)", 1, 1e9,
               "env steps")
      .integer("gradient_steps", &C::gradient_steps,
               "gradient steps per update; -1 = as many as env steps collected", -1, 1e9);
}
// activation, init (of the hidden layers):
template <class C>
Schema<C>& network_choice_options(Schema<C>& s) {
  return s
      .choice("activation", &C::activation, activation_words(),
              "hidden activation: " + nn::activation_names())
      .choice("init", &C::init, init_words(),
              "weight initialiser (default = PyTorch nn.Linear): " + nn::init_names());
}

// What SAC, TD3 and DDPG share. The in-class defaults are SB3's where the three agree;
// learning_rate and hidden are SAC's, and each learner sets its own with Schema::default_for.
struct CommonConfig {
  double learning_rate = 3e-4;
  long buffer_size = 1000000;
  long learning_starts = 100;
  int batch_size = 256;
  double tau = 0.005;
  double gamma = 0.99;
  long train_freq = 1;
  long gradient_steps = 1;
  std::vector<int> hidden = {256, 256};
  nn::Activation activation = nn::Activation::kRelu;
  nn::Init init = nn::Init::kDefault;
  NoiseConfig noise;
};
// learning_rate, buffer_size, learning_starts, batch_size, tau, gamma, train_freq,
// gradient_steps, hidden, activation, init, then noise_schema()'s options.
Schema<CommonConfig> common_schema();
// The context-dependent part of reading: noise_dt (resolve_noise_dt).
void resolve_common(CommonConfig& c, const LearnerContext& ctx);
// The schedule of `c` at its start.
Schedule schedule_of(const CommonConfig& c);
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

}  // namespace rlx::offp
