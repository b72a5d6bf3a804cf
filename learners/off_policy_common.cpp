#include "learners/off_policy_common.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "core/config_error.hpp"

namespace rlx::offp {
namespace {

// The words of a ", "-separated name list (what core/nn's *_names() return), each with the
// enum value its parser gives.
template <class E>
std::vector<std::pair<std::string, E>> words_of(const std::string& names,
                                                E (*from_name)(std::string_view)) {
  std::vector<std::pair<std::string, E>> out;
  std::size_t start = 0;
  while (start < names.size()) {
    const auto comma = names.find(',', start);
    const std::string w =
        trim(names.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (!w.empty()) out.emplace_back(w, from_name(w));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::string, nn::Activation>> activation_words() {
  return words_of(nn::activation_names(), &nn::activation_from_name);
}
std::vector<std::pair<std::string, nn::Init>> init_words() {
  return words_of(nn::init_names(), &nn::init_from_name);
}
std::vector<std::pair<std::string, nn::Loss>> loss_words() {
  return words_of(nn::loss_names(), &nn::loss_from_name);
}

Schema<NoiseConfig> noise_schema() {
  Schema<NoiseConfig> s("exploration noise");
  s.choice("noise_type", &NoiseConfig::type,
           {{"none", NoiseType::kNone},
            {"normal", NoiseType::kNormal},
            {"ornstein_uhlenbeck", NoiseType::kOrnsteinUhlenbeck}},
           "exploration noise added to actions, then clipped to [-1, 1]: none, normal, "
           "ornstein_uhlenbeck")
      .number("noise_sigma", &NoiseConfig::sigma, "", "std of the normal noise / OU sigma", 0, 1e3)
      .number("noise_mu", &NoiseConfig::mu, "", "mean of the noise (normal and OU)", -1e3, 1e3)
      .number("noise_theta", &NoiseConfig::theta, "1/s", "OU mean-reversion rate theta", 0, 1e6)
      .number("noise_dt", &NoiseConfig::dt, "s",
              "OU time step; 0 = the env's control period, or SB3's 1e-2 when the env has none", 0,
              1e6);
  return s;
}

double resolve_noise_dt(double dt, const LearnerContext& ctx) {
  return dt > 0 ? dt : (ctx.dt > 0 ? static_cast<double>(ctx.dt) : 1e-2);
}

ActionNoise::ActionNoise(const NoiseConfig& cfg, int act_dim, int n_envs)
    : cfg_(cfg), state_(Eigen::MatrixXd::Zero(act_dim, n_envs)) {
  if (cfg.type == NoiseType::kOrnsteinUhlenbeck && !(cfg.dt > 0))
    throw std::invalid_argument("ActionNoise: an Ornstein-Uhlenbeck process needs dt > 0");
}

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

void ActionNoise::visit_state(StateVisitor& v, const std::string& prefix) {
  // Column-major act_dim x n_envs is row-major [n_envs, act_dim].
  v.f64(prefix + "ou_state", state_.data(), {state_.cols(), state_.rows()});
}

void Schedule::on_observe(int n_envs) {
  num_timesteps += n_envs;
  ++n_calls;
  if (n_calls % train_freq == 0 && num_timesteps > learning_starts)
    pending += gradient_steps >= 0 ? gradient_steps : train_freq * n_envs;
}

void Schedule::visit_state(StateVisitor& v, const std::string& prefix) {
  v.value(prefix + "num_timesteps", num_timesteps);
  v.value(prefix + "n_calls", n_calls);
  v.value(prefix + "pending", pending);
  v.value(prefix + "n_updates", n_updates);
}

Schema<CommonConfig> common_schema() {
  using C = CommonConfig;
  Schema<C> s("off-policy learner");
  s.number("learning_rate", &C::learning_rate, "", "Adam step size of every network", 0, 1);
  replay_options(s).number("tau", &C::tau, "",
                           "Polyak coefficient of the target networks (1 = hard copy)", 0, 1);
  schedule_options(s).int_list("hidden", &C::hidden, "hidden layer sizes of actor and critics", 1,
                               1e6);
  network_choice_options(s).include(noise_schema(), &C::noise);
  return s;
}

void resolve_common(CommonConfig& c, const LearnerContext& ctx) {
  c.noise.dt = resolve_noise_dt(c.noise.dt, ctx);
}

Schedule schedule_of(const CommonConfig& c) {
  Schedule s;
  s.learning_starts = c.learning_starts;
  s.train_freq = c.train_freq;
  s.gradient_steps = c.gradient_steps;
  return s;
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
  const Eigen::Index t = top.rows(), b = bottom.rows(), r = t + b;
  out.resize(r, top.cols());
  // Column by column: Eigen's assignment of row blocks a few rows tall runs element-wise with
  // runtime sizes (2 % of a SAC Pendulum run for three 4 x 100 concatenations per update).
  for (Eigen::Index j = 0; j < top.cols(); ++j) {
    std::copy_n(top.data() + j * t, t, out.data() + j * r);
    std::copy_n(bottom.data() + j * b, b, out.data() + j * r + t);
  }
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

}  // namespace rlx::offp
