// A2C: the SB3 variant (top) and seed 002's Algorithm 3 (variant meur, bottom).
#include "learners/a2c.hpp"

#include <algorithm>
#include <cmath>

#include "core/config_error.hpp"
#include "core/nn/param_ops.hpp"
#include "learners/specs.hpp"

namespace rlx {

// ===== variant sb3 ==========================================================================

A2c::A2c(const A2cConfig& cfg, const OnPolicyConfig& net, Rng& rng) : cfg_(cfg), ac_(net, rng) {
  if (cfg.use_rms_prop) {
    // SB3 A2C: th.optim.RMSprop(alpha=0.99, eps=rms_prop_eps, weight_decay=0).
    const RmsPropConfig rc{cfg.learning_rate, 0.99, cfg.rms_prop_eps};
    rms_actor_ = RmsProp(ac_.actor.num_params(), rc);
    rms_critic_ = RmsProp(ac_.critic.num_params(), rc);
    rms_log_std_ = RmsProp(ac_.log_std.size(), rc);
  } else {
    const nn::AdamConfig adam{cfg.learning_rate, 0.9, 0.999, 1e-5};
    adam_actor_ = nn::Adam<float>(ac_.actor.num_params(), adam);
    adam_critic_ = nn::Adam<float>(ac_.critic.num_params(), adam);
    adam_log_std_ = nn::Adam<float>(ac_.log_std.size(), adam);
  }
  const int n = ac_.buffer.size();
  order_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order_[static_cast<std::size_t>(i)] = i;
  dlogp_.resize(n);
  dvalue_.resize(n);
}

void A2c::step_optimisers() {
  if (cfg_.use_rms_prop) {
    rms_actor_.step(ac_.actor.params(), ac_.actor.grad());
    rms_critic_.step(ac_.critic.params(), ac_.critic.grad());
    rms_log_std_.step(ac_.log_std, ac_.log_std_grad);
  } else {
    adam_actor_.step(ac_.actor.params(), ac_.actor.grad());
    adam_critic_.step(ac_.critic.params(), ac_.critic.grad());
    adam_log_std_.step(ac_.log_std, ac_.log_std_grad);
  }
}

bool A2c::update(Rng&, LearnerMetrics& metrics) {
  if (!ready_) return false;
  ready_ = false;
  GaussianActorCritic& ac = ac_;
  // One gradient step on the whole rollout (SB3 A2C.train: rollout_buffer.get(None)).
  const int n = ac.buffer.size();
  ac.gather(order_.data(), n);
  ac.evaluate_minibatch();
  auto adv = ac.mb_adv.head(n);
  if (cfg_.normalize_advantage && n > 1) {
    const float mean = adv.mean();
    const float std = std::sqrt((adv.array() - mean).square().sum() / static_cast<float>(n - 1));
    adv = (adv.array() - mean) / (std + 1e-8f);
  }
  // policy loss = -mean(A log pi(a|s)) (Mnih et al. 2016, Algorithm S3);
  // value loss = mse(R, V); loss = pg + ent_coef (-H) + vf_coef vf.
  double pg = 0, vf = 0;
  const float vf_scale = static_cast<float>(cfg_.vf_coef) * 2.0f / static_cast<float>(n);
  for (int k = 0; k < n; ++k) {
    pg += -adv(k) * ac.mb_logp(k);
    dlogp_(k) = -adv(k) / static_cast<float>(n);
    const float err = ac.mb_values(k) - ac.mb_returns(k);
    vf += err * err;
    dvalue_(k) = vf_scale * err;
  }
  ac.zero_grad();
  ac.backward_minibatch(dlogp_, dvalue_, -static_cast<float>(cfg_.ent_coef));
  const float grad_norm = ac.clip_grad_norm(static_cast<float>(cfg_.max_grad_norm));
  step_optimisers();
  ++n_updates_;
  ac.buffer.reset();
  metrics.set("policy_loss", pg / n);
  metrics.set("value_loss", vf / n);
  metrics.set("entropy", ac.entropy());
  metrics.set("grad_norm", grad_norm);
  metrics.set("std", std::exp(ac.log_std.mean()));
  metrics.set("n_updates", static_cast<double>(n_updates_));
  return true;
}

namespace {

void save_rms(TensorStore& out, const std::string& name, const RmsProp& opt) {
  out.put_f32(name + ".square_avg", opt.square_avg.data(), {opt.square_avg.size()});
  out.put_int(name + ".step", opt.steps);
}
void load_rms(const TensorStore& in, const std::string& name, RmsProp& opt) {
  in.get_f32(name + ".square_avg", opt.square_avg.data(),
             static_cast<std::size_t>(opt.square_avg.size()));
  opt.steps = in.get_int(name + ".step");
}

}  // namespace

void A2c::save(TensorStore& out) const {
  ac_.save(out, "");
  if (cfg_.use_rms_prop) {
    save_rms(out, "rmsprop.actor", rms_actor_);
    save_rms(out, "rmsprop.critic", rms_critic_);
    save_rms(out, "rmsprop.log_std", rms_log_std_);
  } else {
    save_adam(out, "adam.actor", adam_actor_);
    save_adam(out, "adam.critic", adam_critic_);
    save_adam(out, "adam.log_std", adam_log_std_);
  }
  out.put_int("a2c.n_updates", n_updates_);
  out.put_int("a2c.ready", ready_ ? 1 : 0);
}

void A2c::load(const TensorStore& in) {
  ac_.load(in, "");
  if (cfg_.use_rms_prop) {
    load_rms(in, "rmsprop.actor", rms_actor_);
    load_rms(in, "rmsprop.critic", rms_critic_);
    load_rms(in, "rmsprop.log_std", rms_log_std_);
  } else {
    load_adam(in, "adam.actor", adam_actor_);
    load_adam(in, "adam.critic", adam_critic_);
    load_adam(in, "adam.log_std", adam_log_std_);
  }
  n_updates_ = in.get_int("a2c.n_updates");
  ready_ = in.get_int("a2c.ready") != 0;
}

// ===== variant meur (seed 002, Algorithm 3) =================================================

namespace {

constexpr float kHalfLog2Pi = 0.91893853320467274f;

float sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }
// sigma = min + (max - min) sigmoid(raw): bounded on both sides, so that -log pi(u) delta
// (line 15) stays bounded on replayed actions.
float bounded_std(float raw, double lo, double hi) {
  return static_cast<float>(lo + (hi - lo) * sigmoid(raw));
}

}  // namespace

A2cMeur::A2cMeur(const A2cMeurConfig& cfg, Rng& rng) : cfg_(cfg) {
  std::vector<int> pi{cfg.obs_dim}, vf{cfg.obs_dim};
  for (int h : cfg.hidden) {
    pi.push_back(h);
    vf.push_back(h);
  }
  pi.push_back(2 * cfg.act_dim);  // mean and (pre-sigmoid) standard deviation
  vf.push_back(1);
  actor_ = nn::Mlp<float>(pi, cfg.activation, nn::Activation::kLinear);
  critic_ = nn::Mlp<float>(vf, cfg.activation, nn::Activation::kLinear);
  init_network(actor_, cfg.init, 0.01f, rng);
  init_network(critic_, cfg.init, 1.0f, rng);
  target_ = critic_;                                               // line 1: V' starts as V
  const nn::AdamConfig adam{cfg.learning_rate, 0.9, 0.999, 1e-7};  // Keras Adam epsilon
  opt_actor_ = nn::Adam<float>(actor_.num_params(), adam);
  opt_critic_ = nn::Adam<float>(critic_.num_params(), adam);
  mem_obs_ = Eigen::MatrixXf::Zero(cfg.obs_dim, cfg.buffer_size);
  mem_next_obs_ = Eigen::MatrixXf::Zero(cfg.obs_dim, cfg.buffer_size);
  mem_u_ = Eigen::MatrixXf::Zero(cfg.act_dim, cfg.buffer_size);
  mem_reward_ = Eigen::VectorXf::Zero(cfg.buffer_size);
  mem_terminal_.assign(static_cast<std::size_t>(cfg.buffer_size), 0);
  pending_u_.resize(cfg.act_dim, cfg.n_envs);
  mb_obs_.resize(cfg.obs_dim, cfg.batch_size);
  mb_next_obs_.resize(cfg.obs_dim, cfg.batch_size);
  mb_u_.resize(cfg.act_dim, cfg.batch_size);
  mb_reward_.resize(cfg.batch_size);
  mb_not_terminal_.resize(cfg.batch_size);
}

void A2cMeur::act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) {
  const auto& out = actor_.forward(obs, ws_);
  const int m = cfg_.act_dim;
  actions.resize(m, obs.cols());
  pending_u_.resize(m, obs.cols());
  for (Eigen::Index e = 0; e < obs.cols(); ++e)
    for (int j = 0; j < m; ++j) {
      const float mu = std::tanh(out(j, e));  // tanh-bounded mean: |mu| <= max torque
      const float sigma = bounded_std(out(m + j, e), cfg_.min_std, cfg_.max_std);
      const float u = mu + sigma * static_cast<float>(rng.normal());
      pending_u_(j, e) = u;
      actions(j, e) = std::clamp(u, -1.0f, 1.0f);  // the torque limit
    }
  has_pending_ = true;
}

void A2cMeur::act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) {
  const auto& out = actor_.forward(obs, ws_);
  actions = out.topRows(cfg_.act_dim).array().tanh();
}

void A2cMeur::observe(const TransitionBatch& b) {
  if (!has_pending_) throw std::logic_error("a2c (meur) observe() without a preceding act()");
  has_pending_ = false;
  for (int e = 0; e < cfg_.n_envs; ++e) {
    const auto i = static_cast<std::size_t>(e);
    const auto slot = static_cast<Eigen::Index>(mem_pos_);
    mem_obs_.col(slot) = b.obs->col(e);
    mem_next_obs_.col(slot) = b.next_obs->col(e);
    mem_u_.col(slot) = pending_u_.col(e);
    mem_reward_(slot) = (*b.rewards)(e);
    mem_terminal_[static_cast<std::size_t>(slot)] = (*b.terminated)[i];
    mem_pos_ = (mem_pos_ + 1) % cfg_.buffer_size;
    mem_size_ = std::min<std::int64_t>(mem_size_ + 1, cfg_.buffer_size);
    if ((*b.terminated)[i] || (*b.truncated)[i]) ++pending_episodes_;
  }
}

bool A2cMeur::update(Rng& rng, LearnerMetrics& metrics) {
  if (pending_episodes_ == 0 || mem_size_ < cfg_.batch_size) return false;
  double critic_loss = 0, actor_loss = 0, mean_std = 0;
  const auto n = pending_episodes_;
  pending_episodes_ = 0;
  for (std::int64_t k = 0; k < n; ++k) train_step(rng, critic_loss, actor_loss, mean_std);
  metrics.set("critic_loss", critic_loss);
  metrics.set("actor_loss", actor_loss);
  metrics.set("std", mean_std);
  metrics.set("train_steps", static_cast<double>(train_steps_));
  return true;
}

void A2cMeur::train_step(Rng& rng, double& critic_loss, double& actor_loss, double& mean_std) {
  // Select the experiences of this training step without replacement.
  const int size = static_cast<int>(mem_size_);
  random_permutation(selected_, size, rng);
  const int n_sel = std::min(cfg_.train_samples, size);
  selected_.resize(static_cast<std::size_t>(n_sel));
  const int m = cfg_.act_dim;
  const auto gamma = static_cast<float>(cfg_.gamma);
  const auto std_range = static_cast<float>(cfg_.max_std - cfg_.min_std);
  double sum_c = 0, sum_a = 0, sum_std = 0;
  long batches = 0;
  for (int epoch = 0; epoch < cfg_.n_epochs; ++epoch) {
    random_permutation(order_, n_sel, rng);  // Keras fit(shuffle=True)
    for (int start = 0; start < n_sel; start += cfg_.batch_size) {
      const int nb = std::min(cfg_.batch_size, n_sel - start);
      for (int k = 0; k < nb; ++k) {
        const int i =
            selected_[static_cast<std::size_t>(order_[static_cast<std::size_t>(start + k)])];
        mb_obs_.col(k) = mem_obs_.col(i);
        mb_next_obs_.col(k) = mem_next_obs_.col(i);
        mb_u_.col(k) = mem_u_.col(i);
        mb_reward_(k) = mem_reward_(i);
        mb_not_terminal_(k) = mem_terminal_[static_cast<std::size_t>(i)] ? 0.0f : 1.0f;
      }
      // Line 13: V*(s) = R + gamma V'(s').
      const auto& v_next = target_.forward(mb_next_obs_.leftCols(nb), ws_);
      const auto& v = critic_.forward_train(mb_obs_.leftCols(nb), tape_critic_);
      dv_.resize(1, nb);
      Eigen::VectorXf& delta = mb_reward_;  // overwritten in place: delta = V* - V
      double c = 0;
      for (int k = 0; k < nb; ++k) {
        const float target = mb_reward_(k) + gamma * mb_not_terminal_(k) * v_next(0, k);
        delta(k) = target - v(0, k);
        c += static_cast<double>(delta(k)) * delta(k);
        dv_(0, k) = -2.0f * delta(k) / static_cast<float>(nb);  // d mean(delta^2) / dV
      }
      // Line 14: the critic step.
      critic_.zero_grad();
      critic_.backward(tape_critic_, dv_);
      opt_critic_.step(critic_.params(), critic_.grad());
      // Line 15: L = -log pi(u | mu, sigma) delta, delta a constant.
      const auto& out = actor_.forward_train(mb_obs_.leftCols(nb), tape_actor_);
      dout_actor_.resize(2 * m, nb);
      double a = 0, s = 0;
      for (int k = 0; k < nb; ++k) {
        const float w = -delta(k) / static_cast<float>(nb);  // dL/dlog pi
        for (int j = 0; j < m; ++j) {
          const float mu = std::tanh(out(j, k)), raw = out(m + j, k);
          const float sigma = bounded_std(raw, cfg_.min_std, cfg_.max_std);
          const float z = (mb_u_(j, k) - mu) / sigma;
          const float logp = -0.5f * z * z - std::log(sigma) - kHalfLog2Pi;
          a += w * logp;
          s += sigma;
          dout_actor_(j, k) = w * z / sigma * (1.0f - mu * mu);  // via tanh
          const float sg = sigmoid(raw);  // d sigma / d raw = (max - min) sg (1 - sg)
          dout_actor_(m + j, k) = w * (z * z - 1.0f) / sigma * std_range * sg * (1.0f - sg);
        }
      }
      actor_.zero_grad();
      actor_.backward(tape_actor_, dout_actor_);
      opt_actor_.step(actor_.params(), actor_.grad());
      sum_c += c / nb;
      sum_a += a;
      sum_std += s / (nb * m);
      ++batches;
    }
  }
  ++train_steps_;
  // Lines 17-18: V' <- V every target_update_interval training steps.
  if (train_steps_ % cfg_.target_update_interval == 0) target_.params() = critic_.params();
  const double nbat = std::max<long>(batches, 1);
  critic_loss = sum_c / nbat;
  actor_loss = sum_a / nbat;
  mean_std = sum_std / nbat;
}

void A2cMeur::save(TensorStore& out) const {
  out.put_f32("actor", actor_.params().data(), {actor_.num_params()});
  out.put_f32("critic", critic_.params().data(), {critic_.num_params()});
  out.put_f32("critic_target", target_.params().data(), {target_.num_params()});
  save_adam(out, "adam.actor", opt_actor_);
  save_adam(out, "adam.critic", opt_critic_);
  const std::int64_t n = cfg_.buffer_size;
  out.put_f32("replay.obs", mem_obs_.data(), {n, cfg_.obs_dim});
  out.put_f32("replay.next_obs", mem_next_obs_.data(), {n, cfg_.obs_dim});
  out.put_f32("replay.u", mem_u_.data(), {n, cfg_.act_dim});
  out.put_f32("replay.reward", mem_reward_.data(), {n});
  std::vector<std::int64_t> term(mem_terminal_.begin(), mem_terminal_.end());
  out.put_i64("replay.terminal", term.data(), {n});
  out.put_int("replay.pos", mem_pos_);
  out.put_int("replay.size", mem_size_);
  out.put_int("a2c.pending_episodes", pending_episodes_);
  out.put_int("a2c.train_steps", train_steps_);
}

void A2cMeur::load(const TensorStore& in) {
  const auto n = static_cast<std::size_t>(cfg_.buffer_size);
  in.get_f32("actor", actor_.params().data(), static_cast<std::size_t>(actor_.num_params()));
  in.get_f32("critic", critic_.params().data(), static_cast<std::size_t>(critic_.num_params()));
  in.get_f32("critic_target", target_.params().data(),
             static_cast<std::size_t>(target_.num_params()));
  load_adam(in, "adam.actor", opt_actor_);
  load_adam(in, "adam.critic", opt_critic_);
  in.get_f32("replay.obs", mem_obs_.data(), n * static_cast<std::size_t>(cfg_.obs_dim));
  in.get_f32("replay.next_obs", mem_next_obs_.data(), n * static_cast<std::size_t>(cfg_.obs_dim));
  in.get_f32("replay.u", mem_u_.data(), n * static_cast<std::size_t>(cfg_.act_dim));
  in.get_f32("replay.reward", mem_reward_.data(), n);
  std::vector<std::int64_t> term(n);
  in.get_i64("replay.terminal", term.data(), n);
  for (std::size_t i = 0; i < n; ++i) mem_terminal_[i] = static_cast<std::uint8_t>(term[i] != 0);
  mem_pos_ = in.get_int("replay.pos");
  mem_size_ = in.get_int("replay.size");
  if (mem_pos_ < 0 || mem_pos_ >= cfg_.buffer_size || mem_size_ < 0 || mem_size_ > cfg_.buffer_size)
    throw std::runtime_error("checkpoint tensor 'replay.pos' or 'replay.size' is out of range");
  pending_episodes_ = in.get_int("a2c.pending_episodes");
  train_steps_ = in.get_int("a2c.train_steps");
  has_pending_ = false;
}

// ===== spec and factory =====================================================================

namespace {

std::unique_ptr<Learner> make_a2c(const LearnerConfig& cfg, const LearnerContext& ctx, Rng& rng) {
  const LearnerSpec spec = a2c_spec();
  const HyperParams hp(cfg, spec);
  const std::string variant = hp.text("variant");
  OnPolicyConfig net = read_on_policy_config(hp, ctx);
  if (variant == "meur") {
    if (net.normalize_obs || net.normalize_reward)
      throw ConfigError("learner.normalize_obs",
                        "variant meur does not normalise observations or rewards");
    A2cMeurConfig c;
    c.obs_dim = ctx.obs_dim;
    c.act_dim = ctx.act_dim;
    c.n_envs = ctx.n_envs;
    c.hidden = net.hidden;
    c.activation = net.activation;
    c.init = net.init;
    c.learning_rate = hp.number("learning_rate");
    c.gamma = hp.number("gamma");
    c.buffer_size = static_cast<int>(hp.integer("buffer_size"));
    c.train_samples = static_cast<int>(hp.integer("train_samples"));
    c.batch_size = static_cast<int>(hp.integer("batch_size"));
    c.n_epochs = static_cast<int>(hp.integer("n_epochs"));
    c.target_update_interval = static_cast<int>(hp.integer("target_update_interval"));
    c.min_std = hp.number("min_std");
    c.max_std = hp.number("max_std");
    if (!(c.max_std > c.min_std))
      throw ConfigError("learner.max_std", "max_std must be greater than min_std");
    return std::make_unique<A2cMeur>(c, rng);
  }
  if (variant != "sb3")
    throw ConfigError("learner.variant", "'" + variant + "' is not a variant; valid: meur, sb3");
  A2cConfig c;
  c.learning_rate = hp.number("learning_rate");
  c.ent_coef = hp.number("ent_coef");
  c.vf_coef = hp.number("vf_coef");
  c.max_grad_norm = hp.number("max_grad_norm");
  c.use_rms_prop = hp.boolean("use_rms_prop");
  c.rms_prop_eps = hp.number("rms_prop_eps");
  c.normalize_advantage = hp.boolean("normalize_advantage");
  net.n_steps = static_cast<int>(hp.integer("n_steps"));
  net.gamma = static_cast<float>(hp.number("gamma"));
  net.gae_lambda = static_cast<float>(hp.number("gae_lambda"));
  return std::make_unique<A2c>(c, net, rng);
}

}  // namespace

LearnerSpec a2c_spec() {
  using K = HyperParam::Kind;
  LearnerSpec s;
  s.name = "a2c";
  s.summary =
      "Advantage actor-critic: SB3 A2C (variant sb3) or seed 002's Algorithm 3 with a target "
      "value network and replay memory (variant meur)";
  s.source =
      "Mnih et al. 2016, arXiv:1602.01783; Stable-Baselines3 A2C defaults; seed 002 "
      "(MEUR thesis) section 3.2, Algorithm 3";
  s.continuous_actions = true;
  s.on_policy = true;
  s.params = {
      {"variant", K::text, "sb3",
       "sb3: SB3 A2C; meur: 002 Algorithm 3 (one-step TD from replay memory, Gaussian policy "
       "with mean and std outputs (mean = tanh(raw), std in [min_std, max_std] by a sigmoid), "
       "target "
       "value network, a = clip(u, -1, 1) with u ~ N(mean, std) and log-prob of u, Adam eps "
       "1e-7 as Keras, no validation split; the thesis "
       "used learning_rate 0.05, gamma 0.9, hidden [100, 100], selu, glorot_uniform)"},
      {"learning_rate", K::number, "7e-4", "optimiser step size", 0, 10},
      {"n_steps", K::integer, "5", "sb3: steps per env per update", 1, 1e8},
      {"gamma", K::number, "0.99", "discount factor", 0, 1},
      {"gae_lambda", K::number, "1.0", "sb3: GAE lambda (1 = n-step returns)", 0, 1},
      {"ent_coef", K::number, "0.0", "sb3: entropy bonus coefficient", -1e6, 1e6},
      {"vf_coef", K::number, "0.5", "sb3: value loss coefficient", 0, 1e6},
      {"max_grad_norm", K::number, "0.5", "sb3: global gradient norm clip", 1e-12, 1e12},
      {"use_rms_prop", K::boolean, "true",
       "sb3: RMSprop (PyTorch, alpha 0.99) instead of Adam (eps 1e-5)"},
      {"rms_prop_eps", K::number, "1e-5", "sb3: RMSprop epsilon (outside the sqrt)", 0, 1},
      {"normalize_advantage", K::boolean, "false", "sb3: normalise advantages per update"},
      {"buffer_size", K::integer, "100000", "meur: replay memory capacity", 1, 1e9},
      {"train_samples", K::integer, "1000",
       "meur: experiences selected per training step (002 section 4.3: 1000)", 1, 1e9},
      {"batch_size", K::integer, "100", "meur: minibatch size (002: 100)", 1, 1e8},
      {"n_epochs", K::integer, "100", "meur: epochs per training step (002: 100)", 1, 1e6},
      {"target_update_interval", K::integer, "1",
       "meur: training steps (one per finished episode) between copies V' <- V", 1, 1e9},
      {"min_std", K::number, "0.05",
       "meur: lower bound of the policy's standard deviation, sigma = min_std + (max_std - "
       "min_std) sigmoid(raw); bounds keep -log pi on replayed actions finite",
       1e-6, 10},
      {"max_std", K::number, "1.0", "meur: upper bound of the policy's standard deviation", 1e-6,
       100},
  };
  add_network_params(s.params);
  s.make = &make_a2c;
  return s;
}

}  // namespace rlx
