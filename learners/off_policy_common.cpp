#include "learners/off_policy_common.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/config_error.hpp"

namespace rlx::offp {

NoiseType noise_type_from_name(const std::string& name) {
  if (name == "none") return NoiseType::kNone;
  if (name == "normal") return NoiseType::kNormal;
  if (name == "ornstein_uhlenbeck") return NoiseType::kOrnsteinUhlenbeck;
  throw ConfigError(
      "learner.noise_type",
      "'" + name + "' is not a noise type; expected none, normal, ornstein_uhlenbeck");
}

ActionNoise::ActionNoise(const NoiseConfig& cfg, int act_dim, int n_envs)
    : cfg_(cfg), state_(Eigen::MatrixXd::Zero(act_dim, n_envs)) {}

void ActionNoise::add_to(Eigen::MatrixXf& actions, Rng& rng) {
  switch (cfg_.type) {
    case NoiseType::kNone:
      return;
    case NoiseType::kNormal:
      for (Eigen::Index j = 0; j < actions.cols(); ++j)
        for (Eigen::Index i = 0; i < actions.rows(); ++i)
          actions(i, j) += static_cast<float>(rng.normal(cfg_.mu, cfg_.sigma));
      return;
    case NoiseType::kOrnsteinUhlenbeck: {
      const double sq = std::sqrt(cfg_.dt);
      for (Eigen::Index j = 0; j < actions.cols(); ++j)
        for (Eigen::Index i = 0; i < actions.rows(); ++i) {
          double& n = state_(i, j);
          n = n + cfg_.theta * (cfg_.mu - n) * cfg_.dt + cfg_.sigma * sq * rng.normal();
          actions(i, j) += static_cast<float>(n);
        }
      return;
    }
  }
}

void ActionNoise::reset(int env) {
  if (env >= 0 && env < state_.cols()) state_.col(env).setZero();
}

void ActionNoise::save(TensorStore& store, const std::string& prefix) const {
  store.put_f64(prefix + "ou_state", state_.data(), {state_.cols(), state_.rows()});
}

void ActionNoise::load(const TensorStore& store, const std::string& prefix) {
  store.get_f64(prefix + "ou_state", state_.data(), static_cast<std::size_t>(state_.size()));
}

void Schedule::on_observe(int n_envs) {
  num_timesteps += n_envs;
  ++n_calls;
  if (n_calls % train_freq == 0 && num_timesteps > learning_starts)
    pending += gradient_steps >= 0 ? gradient_steps : train_freq * n_envs;
}

void Schedule::save(TensorStore& store, const std::string& prefix) const {
  store.put_int(prefix + "num_timesteps", num_timesteps);
  store.put_int(prefix + "n_calls", n_calls);
  store.put_int(prefix + "pending", pending);
  store.put_int(prefix + "n_updates", n_updates);
}

void Schedule::load(const TensorStore& store, const std::string& prefix) {
  num_timesteps = store.get_int(prefix + "num_timesteps");
  n_calls = store.get_int(prefix + "n_calls");
  pending = store.get_int(prefix + "pending");
  n_updates = store.get_int(prefix + "n_updates");
}

std::vector<HyperParam> common_params(const ParamDefaults& d) {
  using K = HyperParam::Kind;
  return {
      {"learning_rate", K::number, d.learning_rate, "Adam step size of every network", 0, 1},
      {"buffer_size", K::integer, "1000000", "replay buffer capacity [transitions]", 1, 1e9},
      {"learning_starts", K::integer, d.learning_starts,
       "env steps of uniform random actions before learning starts", 0, 1e12},
      {"batch_size", K::integer, d.batch_size, "mini-batch size per gradient step", 1, 1e7},
      {"tau", K::number, d.tau, "Polyak coefficient of the target networks (1 = hard copy)", 0, 1},
      {"gamma", K::number, "0.99", "discount factor", 0, 1},
      {"train_freq", K::integer, "1", "update every train_freq env steps (per env)", 1, 1e9},
      {"gradient_steps", K::integer, "1",
       "gradient steps per update; -1 = as many as env steps collected", -1, 1e9},
      {"hidden", K::int_list, d.hidden, "hidden layer sizes of actor and critics", 1, 1e6},
      {"activation", K::text, "relu", "hidden activation: " + nn::activation_names()},
      {"init", K::text, "default",
       "weight initialiser (default = PyTorch nn.Linear): " + nn::init_names()},
      {"noise_type", K::text, d.noise_type,
       "exploration noise added to actions, then clipped to [-1, 1]: none, normal, "
       "ornstein_uhlenbeck"},
      {"noise_sigma", K::number, d.noise_sigma, "std of the normal noise / OU sigma", 0, 1e3},
      {"noise_mu", K::number, "0", "mean of the noise (normal and OU)", -1e3, 1e3},
      {"noise_theta", K::number, "0.15", "OU mean-reversion rate theta", 0, 1e6},
      {"noise_dt", K::number, "0",
       "OU time step; 0 = the env's control period, or SB3's 1e-2 when the env has none", 0, 1e6},
  };
}

CommonConfig read_common(const HyperParams& hp, const LearnerContext& ctx) {
  CommonConfig c;
  c.learning_rate = hp.number("learning_rate");
  c.buffer_size = hp.integer("buffer_size");
  c.learning_starts = hp.integer("learning_starts");
  c.batch_size = static_cast<int>(hp.integer("batch_size"));
  c.tau = hp.number("tau");
  c.gamma = hp.number("gamma");
  c.train_freq = hp.integer("train_freq");
  c.gradient_steps = hp.integer("gradient_steps");
  c.hidden = hp.int_list("hidden");
  c.activation =
      keyed("activation", [&] { return nn::activation_from_name(hp.text("activation")); });
  c.init = keyed("init", [&] { return nn::init_from_name(hp.text("init")); });
  c.noise.type = noise_type_from_name(hp.text("noise_type"));
  c.noise.sigma = hp.number("noise_sigma");
  c.noise.mu = hp.number("noise_mu");
  c.noise.theta = hp.number("noise_theta");
  const double dt = hp.number("noise_dt");
  c.noise.dt = dt > 0 ? dt : (ctx.dt > 0 ? static_cast<double>(ctx.dt) : 1e-2);
  return c;
}

void check_context(const std::string& learner, const LearnerContext& ctx) {
  if (ctx.n_actions > 0)
    throw ConfigError("learner.type", learner +
                                          " needs continuous actions; this env has a "
                                          "discrete action set of " +
                                          std::to_string(ctx.n_actions));
  if (ctx.obs_dim < 1 || ctx.act_dim < 1 || ctx.n_envs < 1)
    throw std::invalid_argument(fmt::format("{}: obs_dim {}, act_dim {}, n_envs {} must be >= 1",
                                            learner, ctx.obs_dim, ctx.act_dim, ctx.n_envs));
}

std::vector<int> layer_sizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> s{in};
  s.insert(s.end(), hidden.begin(), hidden.end());
  s.push_back(out);
  return s;
}

void uniform_actions(Rng& rng, Eigen::MatrixXf& actions) {
  for (Eigen::Index j = 0; j < actions.cols(); ++j)
    for (Eigen::Index i = 0; i < actions.rows(); ++i)
      actions(i, j) = static_cast<float>(rng.uniform(-1.0, 1.0));
}

void concat_rows(const Eigen::MatrixXf& top, const Eigen::MatrixXf& bottom, Eigen::MatrixXf& out) {
  out.resize(top.rows() + bottom.rows(), top.cols());
  out.topRows(top.rows()) = top;
  out.bottomRows(bottom.rows()) = bottom;
}

void store_transitions(const TransitionBatch& b, ReplayBuffer& buffer, ActionNoise& noise,
                       Schedule& sched) {
  const auto n = b.obs->cols();
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    buffer.add(b.obs->col(j).data(), b.actions->col(j).data(), (*b.rewards)(j),
               b.next_obs->col(j).data(), (*b.terminated)[k] != 0);
    if ((*b.terminated)[k] || (*b.truncated)[k]) noise.reset(static_cast<int>(j));
  }
  sched.on_observe(static_cast<int>(n));
}

void save_adam(TensorStore& store, const std::string& name, const nn::Adam<float>& opt) {
  const auto& s = opt.state();
  store.put_f32(name + ".m", s.m.data(), {s.m.size()});
  store.put_f32(name + ".v", s.v.data(), {s.v.size()});
  store.put_int(name + ".step", s.step);
}

void load_adam(const TensorStore& store, const std::string& name, nn::Adam<float>& opt) {
  nn::AdamState<float> s;
  s.m.resize(opt.state().m.size());
  s.v.resize(opt.state().v.size());
  store.get_f32(name + ".m", s.m.data(), static_cast<std::size_t>(s.m.size()));
  store.get_f32(name + ".v", s.v.data(), static_cast<std::size_t>(s.v.size()));
  s.step = store.get_int(name + ".step");
  opt.set_state(std::move(s));
}

}  // namespace rlx::offp
