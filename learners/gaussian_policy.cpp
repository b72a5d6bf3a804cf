#include "learners/gaussian_policy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/config_error.hpp"
#include "core/nn/init.hpp"
#include "core/nn/mlp_store.hpp"
#include "core/nn/param_ops.hpp"
#include "core/random/distribution.hpp"

namespace rlx {
namespace {

constexpr float kHalfLog2Pi = 0.91893853320467274f;  // log(2 pi) / 2

// "a, b, c" -> {"a", "b", "c"}.
std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < list.size()) {
    const auto comma = list.find(',', start);
    const std::string w =
        trim(list.substr(start, comma == std::string::npos ? comma : comma - start));
    if (!w.empty()) out.push_back(w);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

template <class F>
auto config_value(const std::string& key, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw ConfigError("learner." + key, e.what());
  }
}

}  // namespace

void orthogonal_init(Eigen::Ref<Eigen::MatrixXf> w, float gain, Rng& rng) {
  const Eigen::Index rows = w.rows(), cols = w.cols();
  // PyTorch works on the tall orientation (transposing when rows < cols).
  const bool transpose = rows < cols;
  const Eigen::Index r = transpose ? cols : rows, c = transpose ? rows : cols;
  Eigen::MatrixXd a(r, c);
  for (Eigen::Index j = 0; j < c; ++j)
    for (Eigen::Index i = 0; i < r; ++i) a(i, j) = rng.normal();
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(r, c);
  const Eigen::MatrixXd R = qr.matrixQR().topRows(c).triangularView<Eigen::Upper>();
  for (Eigen::Index j = 0; j < c; ++j)
    if (R(j, j) < 0) q.col(j) *= -1.0;  // q *= sign(diag(r)) makes the result unique
  if (transpose)
    w = (gain * q.transpose()).cast<float>();
  else
    w = (gain * q).cast<float>();
}

void init_network(nn::Mlp<float>& net, const std::string& init, float output_gain, Rng& rng) {
  if (init != "orthogonal") {
    net.init(nn::init_from_name(init), rng);
    return;
  }
  // SB3 ActorCriticPolicy(ortho_init=True): mlp_extractor gain sqrt(2), action_net 0.01,
  // value_net 1; biases filled with 0.
  for (int l = 0; l < net.num_layers(); ++l) {
    const float gain = l + 1 == net.num_layers() ? output_gain : std::numbers::sqrt2_v<float>;
    orthogonal_init(net.weight(l), gain, rng);
    net.bias(l).setZero();
  }
}

std::string on_policy_init_names() { return "orthogonal, " + nn::init_names(); }

std::optional<double> none_or_number(const std::string& text, const std::string& key) {
  if (text == "none" || text == "None" || text == "null") return std::nullopt;
  const double v = config_value(key, [&] { return parse_constant(text); });
  if (!(v > 0)) throw ConfigError("learner." + key, "'" + text + "' must be none or > 0");
  return v;
}

void random_permutation(std::vector<int>& idx, int n, Rng& rng) {
  idx.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) idx[static_cast<std::size_t>(i)] = i;
  for (int i = n - 1; i > 0; --i)
    std::swap(idx[static_cast<std::size_t>(i)],
              idx[rng.uniform_index(static_cast<std::uint64_t>(i) + 1)]);
}

std::vector<std::pair<std::string, nn::Activation>> activation_choices() {
  std::vector<std::pair<std::string, nn::Activation>> out;
  for (const std::string& w : split_names(nn::activation_names()))
    out.emplace_back(w, nn::activation_from_name(w));
  return out;
}

std::vector<std::string> on_policy_init_choices() {
  std::vector<std::string> out{"orthogonal"};
  for (const std::string& w : split_names(nn::init_names())) out.push_back(w);
  return out;
}

Schema<NetShape> net_shape_schema() {
  Schema<NetShape> s("network");
  s.int_list("hidden", &NetShape::hidden,
             "hidden layer sizes of the actor and of the critic (separate networks)", 1, 4096);
  s.choice("activation", &NetShape::activation, activation_choices(), "hidden activation");
  s.choice("init", &NetShape::init, on_policy_init_choices(),
           "weight initialiser: orthogonal (SB3 ortho_init: gain sqrt(2) hidden, 0.01 policy "
           "output, 1 value output, zero biases) or an nn initialiser");
  return s;
}

Schema<NetworkOptions> network_schema() {
  Schema<NetworkOptions> s("network");
  s.include(net_shape_schema(), &NetworkOptions::shape);
  s.number("log_std_init", &NetworkOptions::log_std_init, "",
           "initial log standard deviation of pi", -20, 2);
  s.boolean("normalize_obs", &NetworkOptions::normalize_obs,
            "observation normalisation as SB3 VecNormalize (running mean / var, eps 1e-8, clip "
            "10); the statistics are saved in the checkpoint");
  s.boolean("normalize_reward", &NetworkOptions::normalize_reward,
            "reward scaling as SB3 VecNormalize(norm_reward=True): divide by the running std of "
            "the discounted return, clip 10");
  s.number("clip_obs", &NetworkOptions::clip_obs, "", "clip of normalised observations", 1e-6,
           1e300);
  return s;
}

OnPolicyConfig on_policy_config(const NetworkOptions& net, const LearnerContext& ctx) {
  if (ctx.n_actions > 0) throw ConfigError("learner.type", "this learner needs continuous actions");
  if (ctx.obs_dim <= 0 || ctx.act_dim <= 0 || ctx.n_envs <= 0)
    throw std::invalid_argument("on-policy learner: obs_dim, act_dim and n_envs must be > 0");
  OnPolicyConfig c;
  c.obs_dim = ctx.obs_dim;
  c.act_dim = ctx.act_dim;
  c.n_envs = ctx.n_envs;
  c.hidden = net.shape.hidden;
  c.activation = net.shape.activation;
  c.init = net.shape.init;
  c.log_std_init = static_cast<float>(net.log_std_init);
  c.normalize_obs = net.normalize_obs;
  c.normalize_reward = net.normalize_reward;
  c.clip_obs = net.clip_obs;
  return c;
}

GaussianActorCritic::GaussianActorCritic(const OnPolicyConfig& cfg, Rng& rng) : cfg_(cfg) {
  std::vector<int> pi_sizes{cfg.obs_dim}, vf_sizes{cfg.obs_dim};
  for (int h : cfg.hidden) {
    pi_sizes.push_back(h);
    vf_sizes.push_back(h);
  }
  pi_sizes.push_back(cfg.act_dim);
  vf_sizes.push_back(1);
  actor = nn::Mlp<float>(pi_sizes, cfg.activation, nn::Activation::kLinear);
  critic = nn::Mlp<float>(vf_sizes, cfg.activation, nn::Activation::kLinear);
  init_network(actor, cfg.init, 0.01f, rng);
  init_network(critic, cfg.init, 1.0f, rng);
  log_std = Eigen::VectorXf::Constant(cfg.act_dim, cfg.log_std_init);
  log_std_grad = Eigen::VectorXf::Zero(cfg.act_dim);
  buffer = RolloutBuffer(cfg.n_steps, cfg.n_envs, cfg.obs_dim, cfg.act_dim);
  obs_rms = RunningMeanStd(cfg.obs_dim);
  reward_norm = RewardNormalizer(cfg.n_envs, cfg.gamma);

  const int E = cfg.n_envs;
  pending_obs_.resize(cfg.obs_dim, E);
  next_obs_norm_.resize(cfg.obs_dim, E);
  pending_actions_.resize(cfg.act_dim, E);
  pending_logp_.resize(E);
  pending_values_.resize(E);
  rewards_.resize(E);
  next_values_.resize(E);
  ended_.assign(static_cast<std::size_t>(E), 0);
}

void GaussianActorCritic::prepare_obs(const Eigen::MatrixXf& obs, Eigen::MatrixXf& out) const {
  if (obs.rows() != cfg_.obs_dim)
    throw std::invalid_argument("on-policy learner: obs has " + std::to_string(obs.rows()) +
                                " rows, expected obs_dim " + std::to_string(cfg_.obs_dim));
  out.resize(obs.rows(), obs.cols());  // no-op when the shape is unchanged
  if (cfg_.normalize_obs)
    normalize_obs(obs_rms, obs, out, cfg_.clip_obs);
  else
    out = obs;  // same shape: no allocation
}

void GaussianActorCritic::values_of(const Eigen::MatrixXf& obs_norm,
                                    Eigen::Ref<Eigen::VectorXf> out) {
  out = critic.forward(obs_norm, ws_critic_).row(0).transpose();
}

void GaussianActorCritic::act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) {
  if (obs.rows() != cfg_.obs_dim || obs.cols() != cfg_.n_envs)
    throw std::invalid_argument("on-policy act: obs must be obs_dim x n_envs");
  prepare_obs(obs, pending_obs_);
  const auto& mu = actor.forward(pending_obs_, ws_actor_);
  actions.resize(cfg_.act_dim, cfg_.n_envs);
  for (int e = 0; e < cfg_.n_envs; ++e) {
    float logp = 0.0f;
    for (int j = 0; j < cfg_.act_dim; ++j) {
      const float z = static_cast<float>(rng.normal());
      const float a = mu(j, e) + std::exp(log_std(j)) * z;
      pending_actions_(j, e) = a;
      actions(j, e) = std::clamp(a, -1.0f, 1.0f);  // SB3 clips Box actions sent to the env
      logp += -0.5f * z * z - log_std(j) - kHalfLog2Pi;
    }
    pending_logp_(e) = logp;
  }
  values_of(pending_obs_, pending_values_);
  has_pending_ = true;
}

void GaussianActorCritic::act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) {
  prepare_obs(obs, greedy_obs_);
  actions = actor.forward(greedy_obs_, ws_actor_).cwiseMax(-1.0f).cwiseMin(1.0f);
}

PolicyGraph GaussianActorCritic::greedy_graph() const {
  PolicyGraph g;
  g.network = "actor";
  if (cfg_.normalize_obs) {
    PolicyObsNorm z;
    z.mean.assign(obs_rms.mean.data(), obs_rms.mean.data() + obs_rms.mean.size());
    z.var.assign(obs_rms.var.data(), obs_rms.var.data() + obs_rms.var.size());
    z.clip = cfg_.clip_obs;
    z.epsilon = 1e-8;  // normalize_obs's default, which prepare_obs uses
    g.obs_norm = z;
  }
  g.layers = policy_layers(actor);
  g.head = PolicyHead::kClip;
  g.action_rows = cfg_.act_dim;
  return g;
}

bool GaussianActorCritic::observe(const TransitionBatch& b) {
  if (!has_pending_) throw std::logic_error("on-policy observe() without a preceding act()");
  has_pending_ = false;
  const int E = cfg_.n_envs;
  rewards_ = *b.rewards;
  for (int e = 0; e < E; ++e)
    ended_[static_cast<std::size_t>(e)] =
        (*b.terminated)[static_cast<std::size_t>(e)] || (*b.truncated)[static_cast<std::size_t>(e)];
  if (cfg_.normalize_reward) reward_norm.apply(rewards_, ended_);
  if (cfg_.normalize_obs) obs_rms.update(*b.next_obs);
  prepare_obs(*b.next_obs, next_obs_norm_);
  values_of(next_obs_norm_, next_values_);
  // SB3 on_policy_algorithm.py: a time-limit end is bootstrapped inside the reward,
  // r += gamma V(final_obs), so GAE can cut every episode end alike.
  for (int e = 0; e < E; ++e) {
    const auto i = static_cast<std::size_t>(e);
    if ((*b.truncated)[i] && !(*b.terminated)[i]) rewards_(e) += cfg_.gamma * next_values_(e);
  }
  const int base = buffer.pos * E;
  buffer.obs.middleCols(base, E) = pending_obs_;
  buffer.actions.middleCols(base, E) = pending_actions_;
  buffer.log_probs.segment(base, E) = pending_logp_;
  buffer.values.segment(base, E) = pending_values_;
  buffer.rewards.segment(base, E) = rewards_;
  for (int e = 0; e < E; ++e)
    buffer.episode_end[static_cast<std::size_t>(base + e)] = ended_[static_cast<std::size_t>(e)];
  ++buffer.pos;
  if (!buffer.full()) return false;
  // V(s_T) for the envs still running; masked out for those whose episode just ended.
  compute_gae(buffer, next_values_, cfg_.gamma, cfg_.gae_lambda);
  return true;
}

void GaussianActorCritic::gather(const int* idx, int count) {
  if (mb_obs.cols() < count) {
    mb_obs.resize(cfg_.obs_dim, count);
    mb_actions.resize(cfg_.act_dim, count);
    for (auto* v : {&mb_old_logp, &mb_adv, &mb_returns, &mb_old_values, &mb_logp, &mb_values})
      v->resize(count);
  }
  mb_count = count;
  for (int k = 0; k < count; ++k) {
    const int i = idx[k];
    mb_obs.col(k) = buffer.obs.col(i);
    mb_actions.col(k) = buffer.actions.col(i);
    mb_old_logp(k) = buffer.log_probs(i);
    mb_adv(k) = buffer.advantages(i);
    mb_returns(k) = buffer.returns(i);
    mb_old_values(k) = buffer.values(i);
  }
}

void GaussianActorCritic::evaluate_minibatch() {
  const int n = mb_count;
  const auto& mu = actor.forward_train(mb_obs.leftCols(n), tape_actor_);
  const auto& v = critic.forward_train(mb_obs.leftCols(n), tape_critic_);
  dmu_.resize(cfg_.act_dim, n);
  for (int k = 0; k < n; ++k) {
    float logp = 0.0f;
    for (int j = 0; j < cfg_.act_dim; ++j) {
      const float z = (mb_actions(j, k) - mu(j, k)) * std::exp(-log_std(j));
      logp += -0.5f * z * z - log_std(j) - kHalfLog2Pi;
    }
    mb_logp(k) = logp;
    mb_values(k) = v(0, k);
  }
}

void GaussianActorCritic::backward_minibatch(const Eigen::Ref<const Eigen::VectorXf>& dlogp,
                                             const Eigen::Ref<const Eigen::VectorXf>& dvalue,
                                             float dlogstd) {
  const int n = mb_count;
  const auto& mu = tape_actor_.out.back();
  // d log pi / d mu_j = (a_j - mu_j) / sigma_j^2;  d log pi / d log sigma_j = z_j^2 - 1.
  for (int j = 0; j < cfg_.act_dim; ++j) {
    const float inv_sigma = std::exp(-log_std(j));
    float g = dlogstd;
    for (int k = 0; k < n; ++k) {
      const float z = (mb_actions(j, k) - mu(j, k)) * inv_sigma;
      dmu_(j, k) = dlogp(k) * z * inv_sigma;
      g += dlogp(k) * (z * z - 1.0f);
    }
    log_std_grad(j) += g;
  }
  actor.backward_params(tape_actor_, dmu_);
  dv_.resize(1, n);
  dv_.row(0) = dvalue.head(n).transpose();
  critic.backward_params(tape_critic_, dv_);
}

void GaussianActorCritic::zero_grad() {
  actor.zero_grad();
  critic.zero_grad();
  log_std_grad.setZero();
}

float GaussianActorCritic::entropy() const {
  return static_cast<float>(cfg_.act_dim) * (0.5f + kHalfLog2Pi) + log_std.sum();
}

float GaussianActorCritic::clip_grad_norm(float max_norm) {
  return nn::clip_grad_norm({&actor.grad(), &critic.grad(), &log_std_grad}, max_norm);
}

void GaussianActorCritic::visit_state(StateVisitor& v, const std::string& p) {
  visit_mlp(v, p + "actor", actor);
  visit_mlp(v, p + "critic", critic);
  v.f32(p + "log_std", log_std.data(), {log_std.size()});
  buffer.visit_state(v, p + "rollout");
  obs_rms.visit_state(v, p + "obs_rms");
  reward_norm.visit_state(v, p + "reward_norm");
  if (v.loading()) has_pending_ = false;
}

}  // namespace rlx
