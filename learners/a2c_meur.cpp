// Seed 002's Algorithm 3; see a2c_meur.hpp.
#include "learners/a2c_meur.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/config_error.hpp"
#include "core/nn/mlp_store.hpp"
#include "learners/specs.hpp"

namespace rlx {
namespace {

constexpr float kHalfLog2Pi = 0.91893853320467274f;

float sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }
// log N(u | mu, sigma) with z = (u - mu) / sigma.
float normal_logp(float z, float sigma) { return -0.5f * z * z - std::log(sigma) - kHalfLog2Pi; }
// sigma = min + (max - min) sigmoid(raw): bounded on both sides, so that -log pi(u) delta
// (line 15) stays bounded on replayed actions.
float bounded_std(float raw, double lo, double hi) {
  return static_cast<float>(lo + (hi - lo) * sigmoid(raw));
}

}  // namespace

A2cMeur::A2cMeur(const A2cMeurConfig& cfg, Rng& rng)
    : cfg_(cfg), memory_(cfg.buffer_size, cfg.obs_dim, cfg.act_dim) {
  std::vector<int> pi{cfg.obs_dim}, vf{cfg.obs_dim};
  for (int h : cfg.net.hidden) {
    pi.push_back(h);
    vf.push_back(h);
  }
  pi.push_back(2 * cfg.act_dim);  // mean and (pre-sigmoid) standard deviation
  vf.push_back(1);
  actor_ = nn::Mlp<float>(pi, cfg.net.activation, nn::Activation::kLinear);
  critic_ = nn::Mlp<float>(vf, cfg.net.activation, nn::Activation::kLinear);
  init_network(actor_, cfg.net.init, 0.01f, rng);
  init_network(critic_, cfg.net.init, 1.0f, rng);
  target_ = critic_;                                               // line 1: V' starts as V
  const nn::AdamConfig adam{cfg.learning_rate, 0.9, 0.999, 1e-7};  // Keras Adam epsilon
  nn::AdamConfig adam_actor = adam;
  if (cfg.actor_learning_rate > 0) adam_actor.lr = cfg.actor_learning_rate;
  opt_actor_ = nn::Adam<float>(actor_.num_params(), adam_actor);
  opt_critic_ = nn::Adam<float>(critic_.num_params(), adam);
  pending_u_.resize(cfg.act_dim, cfg.n_envs);
  if (cfg.importance_clip > 0) behaviour_logp_ = Eigen::VectorXf::Zero(cfg.buffer_size);
}

void A2cMeur::act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) {
  const auto& out = actor_.forward(obs, ws_);
  const int m = cfg_.act_dim;
  actions.resize(m, obs.cols());
  pending_u_.resize(m, obs.cols());
  pending_logp_.setZero(obs.cols());
  for (Eigen::Index e = 0; e < obs.cols(); ++e)
    for (int j = 0; j < m; ++j) {
      const float mu = mean_of(out(j, e));  // |mu| <= max torque unless linear_mean
      const float sigma = bounded_std(out(m + j, e), cfg_.min_std, cfg_.max_std);
      const auto n = static_cast<float>(rng.normal());
      const float u = mu + sigma * n;
      pending_logp_(e) += normal_logp(n, sigma);
      pending_u_(j, e) = u;
      actions(j, e) = std::clamp(u, -1.0f, 1.0f);  // the torque limit
    }
  has_pending_ = true;
}

void A2cMeur::act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) {
  const auto& out = actor_.forward(obs, ws_);
  if (cfg_.linear_mean)
    actions = out.topRows(cfg_.act_dim).array().min(1.0f).max(-1.0f);
  else
    actions = out.topRows(cfg_.act_dim).array().tanh();
}

std::optional<PolicyGraph> A2cMeur::policy_graph() const {
  // act_greedy: tanh (or the clip) of the mean rows; the sigma rows are not used
  return network_policy("actor", actor_, cfg_.linear_mean ? PolicyHead::kClip : PolicyHead::kTanh,
                        cfg_.act_dim);
}

void A2cMeur::observe(const TransitionBatch& b) {
  if (!has_pending_) throw std::logic_error("a2c_meur observe() without a preceding act()");
  has_pending_ = false;
  for (int e = 0; e < cfg_.n_envs; ++e) {
    const auto i = static_cast<std::size_t>(e);
    if (cfg_.importance_clip > 0) behaviour_logp_(memory_.pos()) = pending_logp_(e);
    memory_.add(b.obs->col(e).data(), pending_u_.col(e).data(), (*b.rewards)(e),
                b.next_obs->col(e).data(), (*b.terminated)[i] != 0);
    if ((*b.terminated)[i] || (*b.truncated)[i]) ++pending_episodes_;
  }
}

bool A2cMeur::update(Rng& rng, LearnerMetrics& metrics) {
  if (pending_episodes_ == 0 || memory_.size() < cfg_.batch_size) return false;
  Losses last;
  const auto n = pending_episodes_;
  pending_episodes_ = 0;
  for (std::int64_t k = 0; k < n; ++k) train_step(rng, last);
  metrics.set("critic_loss", last.critic);
  metrics.set("actor_loss", last.actor);
  metrics.set("std", last.mean_std);
  metrics.set("train_steps", static_cast<double>(train_steps_));
  if (cfg_.target_kl > 0) {
    metrics.set("kl", last.kl);
    metrics.set("actor_epochs", last.actor_epochs);
  }
  return true;
}

void A2cMeur::train_step(Rng& rng, Losses& out) {
  // Select the experiences of this training step without replacement.
  const int size = static_cast<int>(memory_.size());
  random_permutation(selected_, size, rng);
  const int n_sel = std::min(cfg_.train_samples, size);
  selected_.resize(static_cast<std::size_t>(n_sel));
  if (cfg_.target_kl > 0) snapshot_policy();
  Losses sum;
  long batches = 0, actor_batches = 0;
  bool actor_on = true;
  const auto kl_limit = 1.5 * cfg_.target_kl;
  for (int epoch = 0; epoch < cfg_.n_epochs; ++epoch) {
    random_permutation(order_, n_sel, rng);  // Keras fit(shuffle=True)
    for (int start = 0; start < n_sel; start += cfg_.batch_size) {
      const int nb = std::min(cfg_.batch_size, n_sel - start);
      indices_.resize(static_cast<std::size_t>(nb));
      for (int k = 0; k < nb; ++k)
        indices_[static_cast<std::size_t>(k)] =
            selected_[static_cast<std::size_t>(order_[static_cast<std::size_t>(start + k)])];
      memory_.gather(indices_, batch_);
      const double kl = train_minibatch(start, actor_on, sum);
      if (actor_on) {
        ++actor_batches;
        sum.kl = kl;  // the last KL the actor saw, before its last step
      }
      if (actor_on && cfg_.target_kl > 0 && kl > kl_limit) actor_on = false;
      ++batches;
    }
  }
  ++train_steps_;
  // Lines 17-18: V' <- V every target_update_interval training steps.
  if (train_steps_ % cfg_.target_update_interval == 0) target_.params() = critic_.params();
  const double nbat = std::max<long>(batches, 1);
  out.critic = sum.critic / nbat;
  const double nact = std::max<long>(actor_batches, 1);
  out.actor = sum.actor / nact;
  out.mean_std = sum.mean_std / nact;
  out.kl = sum.kl;
  const double per_epoch = std::max(1, (n_sel + cfg_.batch_size - 1) / cfg_.batch_size);
  out.actor_epochs = static_cast<double>(actor_batches) / per_epoch;
}

void A2cMeur::snapshot_policy() {
  const int n_sel = static_cast<int>(selected_.size()), m = cfg_.act_dim;
  indices_.assign(selected_.begin(), selected_.end());
  memory_.gather(indices_, snapshot_batch_);
  const auto& out = actor_.forward(snapshot_batch_.obs, ws_);
  old_mu_.resize(m, n_sel);
  old_sigma_.resize(m, n_sel);
  for (int k = 0; k < n_sel; ++k)
    for (int j = 0; j < m; ++j) {
      old_mu_(j, k) = mean_of(out(j, k));
      old_sigma_(j, k) = bounded_std(out(m + j, k), cfg_.min_std, cfg_.max_std);
    }
}

double A2cMeur::train_minibatch(int start, bool actor_on, Losses& sum) {
  const int nb = static_cast<int>(batch_.obs.cols());
  const int m = cfg_.act_dim;
  const auto gamma = static_cast<float>(cfg_.gamma);
  const auto std_range = static_cast<float>(cfg_.max_std - cfg_.min_std);
  // Line 13: V*(s) = R + gamma V'(s').
  const auto& v_next = target_.forward(batch_.next_obs, ws_);
  const auto& v = critic_.forward_train(batch_.obs, tape_critic_);
  dv_.resize(1, nb);
  delta_.resize(nb);
  double c = 0;
  for (int k = 0; k < nb; ++k) {
    const float not_terminal = 1.0f - batch_.terminated(0, k);
    const float target = batch_.rewards(0, k) + gamma * not_terminal * v_next(0, k);
    delta_(k) = target - v(0, k);
    c += static_cast<double>(delta_(k)) * delta_(k);
    dv_(0, k) = -2.0f * delta_(k) / static_cast<float>(nb);  // d mean(delta^2) / dV
  }
  // Line 14: the critic step.
  critic_.set_grad(tape_critic_, dv_);
  opt_critic_.step(critic_.params(), critic_.grad());
  sum.critic += c / nb;
  if (!actor_on) return 0;
  // Line 15: L = -log pi(u | mu, sigma) delta, delta a constant.
  const auto& out = actor_.forward_train(batch_.obs, tape_actor_);
  dout_actor_.resize(2 * m, nb);
  double a = 0, s = 0, kl = 0;
  for (int k = 0; k < nb; ++k) {
    const auto pos = static_cast<Eigen::Index>(order_[static_cast<std::size_t>(start + k)]);
    float w = -delta_(k) / static_cast<float>(nb);  // dL/dlog pi
    if (cfg_.importance_clip > 0) w *= importance_weight(out, k);
    for (int j = 0; j < m; ++j) {
      const float mu = mean_of(out(j, k)), raw = out(m + j, k);
      const float sigma = bounded_std(raw, cfg_.min_std, cfg_.max_std);
      const float z = (batch_.actions(j, k) - mu) / sigma;
      const float logp = normal_logp(z, sigma);
      a += w * logp;
      s += sigma;
      if (cfg_.target_kl > 0) {  // KL(N(mu0, sigma0) || N(mu, sigma))
        const double s0 = old_sigma_(j, pos), d = old_mu_(j, pos) - mu;
        kl += std::log(sigma / s0) + (s0 * s0 + d * d) / (2.0 * sigma * sigma) - 0.5;
      }
      dout_actor_(j, k) = w * z / sigma * (cfg_.linear_mean ? 1.0f : 1.0f - mu * mu);  // via tanh
      const float sg = sigmoid(raw);  // d sigma / d raw = (max - min) sg (1 - sg)
      dout_actor_(m + j, k) = w * (z * z - 1.0f) / sigma * std_range * sg * (1.0f - sg);
    }
  }
  actor_.set_grad(tape_actor_, dout_actor_);
  opt_actor_.step(actor_.params(), actor_.grad());
  sum.actor += a;
  sum.mean_std += s / (nb * m);
  return kl / nb;
}

float A2cMeur::importance_weight(const Eigen::MatrixXf& out, int k) const {
  const int m = cfg_.act_dim;
  double logp = 0;
  for (int j = 0; j < m; ++j) {
    const float mu = mean_of(out(j, k));
    const float sigma = bounded_std(out(m + j, k), cfg_.min_std, cfg_.max_std);
    const float z = (batch_.actions(j, k) - mu) / sigma;
    logp += normal_logp(z, sigma);
  }
  const double log_b = behaviour_logp_(indices_[static_cast<std::size_t>(k)]);
  return static_cast<float>(std::min(cfg_.importance_clip, std::exp(std::min(logp - log_b, 50.0))));
}

void A2cMeur::visit_state(StateVisitor& v) {
  v.f32("actor", actor_.params().data(), {actor_.num_params()});
  v.f32("critic", critic_.params().data(), {critic_.num_params()});
  v.f32("critic_target", target_.params().data(), {target_.num_params()});
  visit_adam(v, "adam.actor", opt_actor_);
  visit_adam(v, "adam.critic", opt_critic_);
  visit_memory(v);
  v.value("a2c.pending_episodes", pending_episodes_);
  v.value("a2c.train_steps", train_steps_);
  if (v.loading()) has_pending_ = false;
}

// The checkpoint holds the whole ring, buffer_size rows (zeros past the filled part), in
// slot order, with its write position and fill level: the layout of the memory this learner
// kept before it used ReplayBuffer.
void A2cMeur::visit_memory(StateVisitor& v) {
  const long cap = cfg_.buffer_size;
  const int od = cfg_.obs_dim, ad = cfg_.act_dim;
  Eigen::MatrixXf obs = Eigen::MatrixXf::Zero(od, cap), next = Eigen::MatrixXf::Zero(od, cap);
  Eigen::MatrixXf u = Eigen::MatrixXf::Zero(ad, cap);
  Eigen::VectorXf reward = Eigen::VectorXf::Zero(cap);
  std::vector<std::int64_t> terminal(static_cast<std::size_t>(cap), 0);
  std::int64_t pos = memory_.pos(), size = memory_.size();
  if (!v.loading() && size > 0) {
    std::vector<long> all(static_cast<std::size_t>(size));
    for (long i = 0; i < size; ++i) all[static_cast<std::size_t>(i)] = i;
    ReplaySample s;
    memory_.gather(all, s);
    obs.leftCols(size) = s.obs;
    next.leftCols(size) = s.next_obs;
    u.leftCols(size) = s.actions;
    reward.head(size) = s.rewards.row(0).transpose();
    for (long i = 0; i < size; ++i) terminal[static_cast<std::size_t>(i)] = s.terminated(0, i) != 0;
  }
  v.f32("replay.obs", obs.data(), {cap, od});
  v.f32("replay.next_obs", next.data(), {cap, od});
  v.f32("replay.u", u.data(), {cap, ad});
  v.f32("replay.reward", reward.data(), {cap});
  v.i64("replay.terminal", terminal.data(), {cap});
  if (cfg_.importance_clip > 0) v.f32("replay.behaviour_logp", behaviour_logp_.data(), {cap});
  v.value("replay.pos", pos);
  v.value("replay.size", size);
  if (!v.loading()) return;
  if (pos < 0 || pos >= cap || size < 0 || size > cap || (size < cap && pos != size))
    throw std::runtime_error("checkpoint tensor 'replay.pos' or 'replay.size' is out of range");
  // Refill slot by slot; a full ring is written once more up to its position so the next
  // add() overwrites the same slot as before.
  memory_ = ReplayBuffer(cap, od, ad);
  const auto add = [&](long i) {
    memory_.add(obs.col(i).data(), u.col(i).data(), reward(i), next.col(i).data(),
                terminal[static_cast<std::size_t>(i)] != 0);
  };
  for (long i = 0; i < size; ++i) add(i);
  if (size == cap)
    for (long i = 0; i < pos; ++i) add(i);
}

// ===== schema and factory ===================================================================

namespace {

std::unique_ptr<Learner> make_a2c_meur(const LearnerConfig& cfg, const LearnerContext& ctx,
                                       Rng& rng) {
  A2cMeurConfig c = a2c_meur_schema().read(cfg.values, "learner");
  if (ctx.n_actions > 0) throw ConfigError("learner.type", "a2c_meur needs continuous actions");
  if (ctx.obs_dim <= 0 || ctx.act_dim <= 0 || ctx.n_envs <= 0)
    throw std::invalid_argument("a2c_meur: obs_dim, act_dim and n_envs must be > 0");
  if (!(c.max_std > c.min_std))
    throw ConfigError("learner.max_std", "max_std must be greater than min_std");
  c.obs_dim = ctx.obs_dim;
  c.act_dim = ctx.act_dim;
  c.n_envs = ctx.n_envs;
  return std::make_unique<A2cMeur>(c, rng);
}

}  // namespace

const Schema<A2cMeurConfig>& a2c_meur_schema() {
  static const Schema<A2cMeurConfig> s = [] {
    using C = A2cMeurConfig;
    Schema<C> t("learner a2c_meur");
    t.number("learning_rate", &C::learning_rate, "",
             "Adam step size of actor and critic (eps 1e-7 as Keras; the thesis used 0.05)", 0, 10);
    t.number("gamma", &C::gamma, "", "discount factor (the thesis used 0.9)", 0, 1);
    t.integer("buffer_size", &C::buffer_size, "replay memory capacity", 1, 1e9);
    t.integer("train_samples", &C::train_samples,
              "experiences selected per training step (002 section 4.3: 1000)", 1, 1e9);
    t.integer("batch_size", &C::batch_size, "minibatch size (002: 100)", 1, 1e8);
    t.integer("n_epochs", &C::n_epochs, "epochs per training step (002: 100)", 1, 1e6);
    t.integer("target_update_interval", &C::target_update_interval,
              "training steps (one per finished episode) between copies V' <- V", 1, 1e9);
    t.number("min_std", &C::min_std, "",
             "lower bound of the policy's standard deviation, sigma = min_std + (max_std - "
             "min_std) sigmoid(raw); bounds keep -log pi on replayed actions finite",
             1e-6, 10);
    t.number("max_std", &C::max_std, "", "upper bound of the policy's standard deviation", 1e-6,
             100);
    t.number("target_kl", &C::target_kl, "",
             "ours: stop the actor's epochs of a training step once a minibatch's mean "
             "KL(pi_before || pi) exceeds 1.5 target_kl (SB3 PPO's rule; the critic keeps its "
             "epochs); 0 = off (Algorithm 3 as printed)",
             0, 100);
    t.number("actor_learning_rate", &C::actor_learning_rate, "",
             "ours: the actor's Adam step where it differs from learning_rate; 0 = "
             "learning_rate",
             0, 10);
    t.number("importance_clip", &C::importance_clip, "",
             "ours: weight line 15's loss on a replayed action by min(c, pi(u|s) / b(u|s)), b "
             "the policy that acted (truncated importance weight, as ACER); 0 = off",
             0, 1e6);
    t.boolean("linear_mean", &C::linear_mean,
              "ours: the policy mean is the raw output (002 section 4.3: a linear output "
              "layer) and only the applied action is clipped to the torque limit; false: "
              "mean = tanh(raw)");
    t.include(net_shape_schema(), &C::net);
    return t;
  }();
  return s;
}

LearnerSpec a2c_meur_spec() {
  LearnerSpec s;
  s.name = "a2c_meur";
  s.summary =
      "Seed 002's Algorithm 3: one-step TD actor-critic from a replay memory, Gaussian policy "
      "with mean and std outputs, target value network";
  s.source =
      "seed 002 (MEUR thesis) section 3.2, Algorithm 3 (the thesis used learning_rate 0.05, "
      "gamma 0.9, hidden [100, 100], selu, glorot_uniform)";
  s.continuous_actions = true;
  s.on_policy = true;
  s.params = a2c_meur_schema().describe();
  s.make = &make_a2c_meur;
  return s;
}

}  // namespace rlx
