// REINFORCE with a Gaussian policy and an optional baseline; see reinforce.hpp.
#include "learners/reinforce.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/config_error.hpp"
#include "core/nn/mlp_store.hpp"
#include "learners/gaussian_policy.hpp"
#include "learners/off_policy_common.hpp"
#include "learners/specs.hpp"

namespace rlx {

Reinforce::Reinforce(const ReinforceConfig& cfg, Rng& rng) : cfg_(cfg) {
  actor_ = nn::Mlp<float>(offp::layer_sizes(cfg.obs_dim, cfg.hidden, cfg.act_dim), cfg.activation,
                          nn::Activation::kLinear);
  init_network(actor_, cfg.init, 0.01f, rng);
  if (cfg.baseline == ReinforceBaseline::kValue) {
    critic_ = nn::Mlp<float>(offp::layer_sizes(cfg.obs_dim, cfg.hidden, 1), cfg.activation,
                             nn::Activation::kLinear);
    init_network(critic_, cfg.init, 1.0f, rng);
    opt_critic_ = nn::Adam<float>(critic_.num_params(), {cfg.vf_learning_rate, 0.9, 0.999, 1e-8});
  }
  log_std_ = Eigen::VectorXf::Constant(cfg.act_dim, static_cast<float>(cfg.log_std_init));
  log_std_grad_ = Eigen::VectorXf::Zero(cfg.act_dim);
  const nn::AdamConfig adam{cfg.learning_rate, 0.9, 0.999, 1e-8};
  opt_actor_ = nn::Adam<float>(actor_.num_params(), adam);
  opt_log_std_ = nn::Adam<float>(cfg.act_dim, adam);
  traj_.resize(static_cast<std::size_t>(cfg.n_envs));
  ep_return_.assign(static_cast<std::size_t>(cfg.n_envs), 0.0);
  pending_u_.resize(cfg.act_dim, cfg.n_envs);
  one_obs_.resize(cfg.obs_dim, 1);
}

float Reinforce::squash(float u) const {
  return cfg_.squash == ReinforceSquash::kTanh ? std::tanh(u) : std::clamp(u, -1.0f, 1.0f);
}

void Reinforce::act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) {
  const auto& mu = actor_.forward(obs, ws_);
  actions.resize(cfg_.act_dim, obs.cols());
  pending_u_.resize(cfg_.act_dim, obs.cols());
  for (Eigen::Index e = 0; e < obs.cols(); ++e)
    for (int j = 0; j < cfg_.act_dim; ++j) {
      const float u = mu(j, e) + std::exp(log_std_(j)) * static_cast<float>(rng.normal());
      pending_u_(j, e) = u;
      actions(j, e) = squash(u);
    }
  has_pending_ = true;
}

void Reinforce::act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) {
  const auto& mu = actor_.forward(obs, ws_);
  actions.resize(cfg_.act_dim, obs.cols());
  for (Eigen::Index e = 0; e < obs.cols(); ++e)
    for (int j = 0; j < cfg_.act_dim; ++j) actions(j, e) = squash(mu(j, e));
}

std::optional<PolicyGraph> Reinforce::policy_graph() const {
  PolicyGraph g;  // act_greedy: squash(mu)
  g.network = "actor";
  g.layers = policy_layers(actor_);
  g.head = cfg_.squash == ReinforceSquash::kTanh ? PolicyHead::kTanh : PolicyHead::kClip;
  g.action_rows = cfg_.act_dim;
  return g;
}

void Reinforce::observe(const TransitionBatch& b) {
  if (!has_pending_) throw std::logic_error("reinforce: observe() without a preceding act()");
  has_pending_ = false;
  for (int e = 0; e < cfg_.n_envs; ++e) {
    const auto i = static_cast<std::size_t>(e);
    Trajectory& t = traj_[i];
    for (int k = 0; k < cfg_.obs_dim; ++k) t.obs.push_back((*b.obs)(k, e));
    for (int j = 0; j < cfg_.act_dim; ++j) t.u.push_back(pending_u_(j, e));
    t.reward.push_back((*b.rewards)(e));
    ep_return_[i] += (*b.rewards)(e);
    const bool terminated = (*b.terminated)[i], truncated = (*b.truncated)[i];
    if (terminated || truncated) finish_episode(e, !terminated, b.next_obs->col(e));
  }
}

void Reinforce::finish_episode(int env, bool time_limit,
                               const Eigen::Ref<const Eigen::VectorXf>& last_obs) {
  Trajectory& t = traj_[static_cast<std::size_t>(env)];
  // G_k = r_k + gamma G_{k+1} (eq. 2.42's partial return); after a time limit the episode
  // continues in principle, so G_N = V(s_N) when there is a value network, else 0.
  float g = 0.0f;
  if (time_limit && cfg_.baseline == ReinforceBaseline::kValue) {
    one_obs_ = last_obs;
    g = critic_.forward(one_obs_, ws_)(0, 0);
  }
  const auto n = t.reward.size();
  const auto start = batch_ret_.size();
  batch_ret_.resize(start + n);
  const auto gamma = static_cast<float>(cfg_.gamma);
  for (std::size_t k = n; k-- > 0;) {
    g = t.reward[k] + gamma * g;
    batch_ret_[start + k] = g;
  }
  batch_obs_.insert(batch_obs_.end(), t.obs.begin(), t.obs.end());
  batch_u_.insert(batch_u_.end(), t.u.begin(), t.u.end());
  batch_ep_returns_.push_back(ep_return_[static_cast<std::size_t>(env)]);
  ep_return_[static_cast<std::size_t>(env)] = 0.0;
  t.obs.clear();
  t.u.clear();
  t.reward.clear();
  ++batch_episodes_;
}

bool Reinforce::update(Rng&, LearnerMetrics& metrics) {
  if (batch_episodes_ < cfg_.episodes_per_update) return false;
  const auto n = static_cast<Eigen::Index>(batch_ret_.size());
  const Eigen::Map<const Eigen::MatrixXf> obs(batch_obs_.data(), cfg_.obs_dim, n);
  const Eigen::Map<const Eigen::MatrixXf> u(batch_u_.data(), cfg_.act_dim, n);
  const Eigen::Map<const Eigen::VectorXf> ret(batch_ret_.data(), n);
  const float inv_n = 1.0f / static_cast<float>(n);

  // Baseline b(s_k) (eq. 2.44) and advantage G_k - b(s_k).
  adv_ = ret;
  if (cfg_.baseline == ReinforceBaseline::kValue) {
    adv_ -= critic_.forward(obs, ws_).row(0).transpose();
  } else if (cfg_.baseline == ReinforceBaseline::kMean) {
    adv_.array() -= ret.mean();
  }
  if (cfg_.normalize_advantage && n > 1) {
    const float mean = adv_.mean();
    const float std = std::sqrt((adv_.array() - mean).square().sum() / static_cast<float>(n - 1));
    adv_ = (adv_.array() - mean) / (std + 1e-8f);
  }

  // Policy step on J = -(1/N) sum_k log pi(u_k|s_k) A_k, with
  //   log pi = sum_j [-(u_j - mu_j)^2 / (2 sigma_j^2) - log sigma_j - log(2 pi) / 2]
  //   d log pi / d mu_j = (u_j - mu_j) / sigma_j^2,  d log pi / d log sigma_j = z_j^2 - 1.
  const auto& mu = actor_.forward_train(obs, tape_actor_);
  dmu_.resize(cfg_.act_dim, n);
  log_std_grad_.setZero();
  double pg = 0;
  for (Eigen::Index k = 0; k < n; ++k)
    for (int j = 0; j < cfg_.act_dim; ++j) {
      const float sigma = std::exp(log_std_(j));
      const float z = (u(j, k) - mu(j, k)) / sigma;
      const float logp = -0.5f * z * z - log_std_(j) - 0.91893853320467274f;
      const float w = -adv_(k) * inv_n;  // dJ / dlog pi
      pg += static_cast<double>(w) * logp;
      dmu_(j, k) = w * z / sigma;
      log_std_grad_(j) += w * (z * z - 1.0f);
    }
  actor_.zero_grad();
  actor_.backward_params(tape_actor_, dmu_);
  opt_actor_.step(actor_.params(), actor_.grad());
  if (cfg_.learn_log_std) opt_log_std_.step(log_std_, log_std_grad_);

  // Value baseline: vf_steps Adam steps on mean (V(s_k) - G_k)^2.
  double vf = 0;
  if (cfg_.baseline == ReinforceBaseline::kValue) {
    dv_.resize(1, n);
    for (int step = 0; step < cfg_.vf_steps; ++step) {
      const auto& v = critic_.forward_train(obs, tape_critic_);
      double sq = 0;
      for (Eigen::Index k = 0; k < n; ++k) {
        const float err = v(0, k) - ret(k);
        sq += static_cast<double>(err) * err;
        dv_(0, k) = 2.0f * err * inv_n;
      }
      if (step == 0) vf = sq / static_cast<double>(n);
      critic_.zero_grad();
      critic_.backward_params(tape_critic_, dv_);
      opt_critic_.step(critic_.params(), critic_.grad());
    }
  }
  ++n_updates_;
  double mean_ret = 0;
  for (double r : batch_ep_returns_) mean_ret += r;
  mean_ret /= static_cast<double>(batch_ep_returns_.size());
  metrics.set("policy_loss", pg);
  if (cfg_.baseline == ReinforceBaseline::kValue) metrics.set("value_loss", vf);
  metrics.set("episode_return", mean_ret);
  metrics.set("std", std::exp(log_std_.mean()));
  metrics.set("batch_steps", static_cast<double>(n));
  metrics.set("n_updates", static_cast<double>(n_updates_));
  batch_obs_.clear();
  batch_u_.clear();
  batch_ret_.clear();
  batch_ep_returns_.clear();
  batch_episodes_ = 0;
  return true;
}

void Reinforce::visit_state(StateVisitor& v) {
  visit_mlp(v, "actor", actor_);
  v.f32("actor.log_std", log_std_.data(), {log_std_.size()});
  visit_adam(v, "adam.actor", opt_actor_);
  visit_adam(v, "adam.log_std", opt_log_std_);
  if (cfg_.baseline == ReinforceBaseline::kValue) {
    visit_mlp(v, "critic", critic_);
    visit_adam(v, "adam.critic", opt_critic_);
  }
  visit_trajectories(v);
  v.value("reinforce.batch_episodes", batch_episodes_);
  v.value("reinforce.n_updates", n_updates_);
  if (v.loading()) has_pending_ = false;
}

// The unfinished episodes and the finished ones waiting for the update, as flat vectors
// whose lengths are checked against each other on load.
void Reinforce::visit_trajectories(StateVisitor& v) {
  const auto od = static_cast<std::size_t>(cfg_.obs_dim),
             ad = static_cast<std::size_t>(cfg_.act_dim);
  for (std::size_t e = 0; e < traj_.size(); ++e) {
    const std::string p = "reinforce.env" + std::to_string(e);
    Trajectory t = traj_[e];
    v.vector(p + ".obs", t.obs);
    v.vector(p + ".u", t.u);
    v.vector(p + ".reward", t.reward);
    const auto len = t.reward.size();
    if (t.obs.size() != len * od || t.u.size() != len * ad)
      throw std::runtime_error("checkpoint tensors '" + p + ".*' have inconsistent sizes");
    if (v.loading()) traj_[e] = std::move(t);
  }
  std::vector<double> ep = ep_return_;
  v.vector("reinforce.ep_return", ep);
  if (ep.size() != ep_return_.size())
    throw std::runtime_error("checkpoint tensor 'reinforce.ep_return' has the wrong size");
  ep_return_ = ep;
  v.vector("reinforce.batch.obs", batch_obs_);
  v.vector("reinforce.batch.u", batch_u_);
  v.vector("reinforce.batch.return", batch_ret_);
  v.vector("reinforce.batch.episode_returns", batch_ep_returns_);
  if (batch_obs_.size() != batch_ret_.size() * od || batch_u_.size() != batch_ret_.size() * ad)
    throw std::runtime_error("checkpoint tensors 'reinforce.batch.*' have inconsistent sizes");
}

// ===== schema and factory ===================================================================

namespace {

std::unique_ptr<Learner> make_reinforce(const LearnerConfig& cfg, const LearnerContext& ctx,
                                        Rng& rng) {
  ReinforceConfig c = reinforce_schema().read(cfg.values, "learner");
  offp::check_context("reinforce", ctx);
  c.obs_dim = ctx.obs_dim;
  c.act_dim = ctx.act_dim;
  c.n_envs = ctx.n_envs;
  if (!(c.vf_learning_rate > 0)) c.vf_learning_rate = c.learning_rate;
  return std::make_unique<Reinforce>(c, rng);
}

}  // namespace

const Schema<ReinforceConfig>& reinforce_schema() {
  static const Schema<ReinforceConfig> s = [] {
    using C = ReinforceConfig;
    Schema<C> t("learner reinforce");
    t.number("learning_rate", &C::learning_rate, "",
             "Adam step size of the policy (mean and log_std)", 0, 10);
    t.number("vf_learning_rate", &C::vf_learning_rate, "",
             "Adam step size of the value baseline; 0 = learning_rate", 0, 10);
    t.number("gamma", &C::gamma, "", "discount factor of the returns G_k", 0, 1);
    t.choice("baseline", &C::baseline,
             {{"value", ReinforceBaseline::kValue},
              {"mean", ReinforceBaseline::kMean},
              {"none", ReinforceBaseline::kNone}},
             "b(s_k) of eq. 2.44: value (a value network fitted to G_k), mean (the mean G_k of "
             "the update's steps), none (eq. 2.43)");
    t.integer("episodes_per_update", &C::episodes_per_update,
              "finished episodes per gradient step (001: the latest trajectory)", 1, 1e6);
    t.integer("vf_steps", &C::vf_steps,
              "value baseline: Adam steps on mean (V - G)^2 per update (full batch)", 1, 1e6);
    t.number("log_std_init", &C::log_std_init, "", "initial log standard deviation of the Gaussian",
             -20, 5);
    t.boolean("learn_log_std", &C::learn_log_std,
              "true: log_std is learned by the policy gradient; false: held at log_std_init");
    t.choice("squash", &C::squash,
             {{"clip", ReinforceSquash::kClip}, {"tanh", ReinforceSquash::kTanh}},
             "clip: a = clip(u, -1, 1) (SB3); tanh: a = tanh(u); the log-prob is that of u");
    t.boolean("normalize_advantage", &C::normalize_advantage,
              "standardise G_k - b(s_k) over each update's steps");
    t.int_list("hidden", &C::hidden, "hidden layer sizes of the policy and value networks", 1, 1e6);
    t.choice("activation", &C::activation, activation_choices(), "hidden activation");
    t.choice("init", &C::init, on_policy_init_choices(),
             "orthogonal (SB3 gains: hidden sqrt 2, policy output 0.01, value output 1, zero "
             "biases) or an nn initialiser");
    return t;
  }();
  return s;
}

LearnerSpec reinforce_spec() {
  LearnerSpec s;
  s.name = "reinforce";
  s.summary =
      "REINFORCE: Monte-Carlo policy gradient with a Gaussian policy and a value, mean-return "
      "or no baseline";
  s.source = "Williams 1992 (Machine Learning 8); seed 001 section 2.3.2, eqs. 2.42-2.44";
  s.continuous_actions = true;
  s.on_policy = true;
  s.params = reinforce_schema().describe();
  s.make = &make_reinforce;
  return s;
}

}  // namespace rlx
