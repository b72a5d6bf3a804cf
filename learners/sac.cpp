// SAC, following Stable-Baselines3's sac/sac.py train() line by line (CleanRL's sac_continuous
// _action.py has the same order). Per gradient step on a replay batch (s, a, r, s', d):
//   1. a~ ~ pi(.|s) by reparameterisation, with log pi(a~|s)             (SAC eq. 11, 21)
//   2. alpha = exp(log_alpha) (the value BEFORE this step's alpha update is used below);
//      ent_coef_loss = -mean(log_alpha (log pi + target_entropy))      (SAC eq. 18)
//   3. y = r + gamma (1 - d) (min_i Q'_i(s', a') - alpha log pi(a'|s')),  a' ~ pi(.|s')
//   4. critic_loss = 0.5 sum_i mse(Q_i(s, a), y)                         (SAC eq. 5)
//   5. actor_loss = mean(alpha log pi(a~|s) - min_i Q_i(s, a~)) with the UPDATED critics (eq. 12)
//   6. every target_update_interval steps: Q'_i <- tau Q_i + (1 - tau) Q'_i
#include "learners/sac.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/config_error.hpp"
#include "core/expr/expression.hpp"
#include "core/learn/policy_graph.hpp"
#include "core/learn/replay_buffer.hpp"
#include "core/nn/loss.hpp"
#include "core/nn/param_ops.hpp"
#include "core/random/distribution.hpp"
#include "learners/specs.hpp"

namespace rlx {
namespace sac {

namespace {

// The squashed Gaussian's transcendental functions (exp, tanh, log) over 16 samples at a
// time, so that Eigen's vectorised versions run instead of one libm call per entry (which
// were 6 % of a SAC Pendulum run). Values are gathered from and scattered to the strided
// rows of the batch matrices; padding lanes hold zeros and are never stored.
using Lanes = Eigen::Array<float, 16, 1>;
constexpr Eigen::Index kChunk = 16;

Lanes log_std_of(const Eigen::MatrixXf& out, Eigen::Index row, Eigen::Index b0, Eigen::Index w) {
  Lanes v = Lanes::Zero();
  // std::clamp keeps a NaN (a diverged actor stays visible), which Eigen's max / min do not
  for (Eigen::Index k = 0; k < w; ++k) v(k) = std::clamp(out(row, b0 + k), kLogStdMin, kLogStdMax);
  return v;
}

Lanes gather(const Eigen::MatrixXf& m, Eigen::Index row, Eigen::Index b0, Eigen::Index w) {
  Lanes v = Lanes::Zero();
  for (Eigen::Index k = 0; k < w; ++k) v(k) = m(row, b0 + k);
  return v;
}

void scatter(const Lanes& v, Eigen::MatrixXf& m, Eigen::Index row, Eigen::Index b0,
             Eigen::Index w) {
  for (Eigen::Index k = 0; k < w; ++k) m(row, b0 + k) = v(k);
}

}  // namespace

void sample_squashed(const Eigen::MatrixXf& out, Rng& rng, Eigen::MatrixXf& eps, Eigen::MatrixXf& a,
                     Eigen::MatrixXf& logp) {
  const Eigen::Index A = out.rows() / 2, n = out.cols();
  eps.resize(A, n);
  a.resize(A, n);
  logp.resize(1, n);
  // eps in the order (sample, then action), as the per-entry loop drew them.
  for (Eigen::Index k = 0; k < eps.size(); ++k) eps(k) = static_cast<float>(rng.normal());
  const float half_log_2pi = static_cast<float>(0.5 * std::log(2.0 * std::numbers::pi));
  for (Eigen::Index b0 = 0; b0 < n; b0 += kChunk) {
    const Eigen::Index w = std::min(kChunk, n - b0);
    Lanes lp = Lanes::Zero();
    for (Eigen::Index j = 0; j < A; ++j) {
      const Lanes log_std = log_std_of(out, A + j, b0, w);
      const Lanes e = gather(eps, j, b0, w);
      const Lanes t = (gather(out, j, b0, w) + log_std.exp() * e).tanh();
      scatter(t, a, j, b0, w);
      // log N(u; mu, std) = -eps^2/2 - log std - log sqrt(2 pi); tanh change of variables.
      lp += -0.5f * e * e - log_std - half_log_2pi - (1.0f - t * t + kTanhEps).log();
    }
    scatter(lp, logp, 0, b0, w);
  }
}

void squashed_backward(const Eigen::MatrixXf& out, const Eigen::MatrixXf& eps,
                       const Eigen::MatrixXf& a, const Eigen::MatrixXf& dj_da, float alpha_w,
                       Eigen::MatrixXf& dout) {
  const Eigen::Index A = a.rows(), n = a.cols();
  dout.resize(2 * A, n);
  for (Eigen::Index b0 = 0; b0 < n; b0 += kChunk) {
    const Eigen::Index w = std::min(kChunk, n - b0);
    for (Eigen::Index j = 0; j < A; ++j) {
      const Lanes t = gather(a, j, b0, w);
      const Lanes one_m_t2 = 1.0f - t * t;
      const Lanes dj_du =
          (gather(dj_da, j, b0, w) + alpha_w * 2.0f * t / (one_m_t2 + kTanhEps)) * one_m_t2;
      const Lanes raw = gather(out, A + j, b0, w);
      const Lanes std = log_std_of(out, A + j, b0, w).exp();
      const Lanes dlog_std = dj_du * std * gather(eps, j, b0, w) - alpha_w;
      scatter(dj_du, dout, j, b0, w);
      // torch.clamp's gradient: zero where the clamp is active
      scatter((raw >= kLogStdMin && raw <= kLogStdMax).select(dlog_std, 0.0f), dout, A + j, b0, w);
    }
  }
}

}  // namespace sac

namespace {

using Mat = Eigen::MatrixXf;
using nn::Mlp;

// SAC's hyperparameters; actor_hidden / critic_hidden [] mean common.hidden.
struct SacConfig {
  offp::CommonConfig common;
  std::vector<int> actor_hidden, critic_hidden;
  std::string ent_coef = "auto";        // "auto", "auto_<init>" or a fixed positive number
  std::string target_entropy = "auto";  // "auto" (= -act_dim) or a number
  long target_update_interval = 1;
};

Schema<SacConfig> sac_schema() {
  Schema<SacConfig> s("learner sac");
  s.include(offp::common_schema(), &SacConfig::common)
      .int_list("actor_hidden", &SacConfig::actor_hidden, "actor hidden sizes; [] = hidden", 1, 1e6)
      .int_list("critic_hidden", &SacConfig::critic_hidden, "critic hidden sizes; [] = hidden", 1,
                1e6)
      .text("ent_coef", &SacConfig::ent_coef,
            "entropy coefficient alpha: auto (learned, starts at 1), auto_<init> (learned, starts "
            "at init) or a fixed positive number")
      .text("target_entropy", &SacConfig::target_entropy,
            "entropy target of the learned alpha; auto = -act_dim")
      .integer("target_update_interval", &SacConfig::target_update_interval,
               "gradient steps between Polyak updates of the target critics", 1, 1e9)
      .default_for("learning_rate", "3e-4")
      .default_for("hidden", "[256, 256]");
  return s;
}

// What ent_coef and target_entropy resolve to.
struct Entropy {
  bool auto_alpha = true;
  double alpha_init = 1.0;  // "auto" starts at 1 (SB3); "auto_0.1" at 0.1; a number is fixed
  double target = 0.0;
};

class SacLearner final : public Learner {
 public:
  SacLearner(const SacConfig& cfg, const Entropy& entropy, const LearnerContext& ctx, Rng& rng)
      : cfg_(cfg),
        entropy_(entropy),
        ctx_(ctx),
        buffer_(cfg.common.buffer_size, ctx.obs_dim, ctx.act_dim),
        sched_(offp::schedule_of(cfg.common)),
        noise_(cfg.common.noise, ctx.act_dim, ctx.n_envs) {
    const auto& c = cfg.common;
    const auto& actor_hidden = cfg.actor_hidden.empty() ? c.hidden : cfg.actor_hidden;
    const auto& critic_hidden = cfg.critic_hidden.empty() ? c.hidden : cfg.critic_hidden;
    const nn::AdamConfig adam{.lr = c.learning_rate};
    // SB3 Actor: latent = mlp(obs); mu = Linear(latent), log_std = Linear(latent). Two linear
    // heads on one latent are one linear layer with 2 act_dim outputs (same init fan-in).
    actor_ = Mlp<float>(offp::layer_sizes(ctx.obs_dim, actor_hidden, 2 * ctx.act_dim), c.activation,
                        nn::Activation::kLinear);
    actor_.init(c.init, rng);
    actor_opt_ = nn::Adam<float>(actor_.num_params(), adam);
    for (int i = 0; i < 2; ++i) {
      Mlp<float> q(offp::layer_sizes(ctx.obs_dim + ctx.act_dim, critic_hidden, 1), c.activation,
                   nn::Activation::kLinear);
      q.init(c.init, rng);
      critics_[i] = q;
      critic_targets_[i] = q;
      critic_opts_[i] = nn::Adam<float>(q.num_params(), adam);
    }
    for (auto& w : won_) w.reserve(static_cast<std::size_t>(c.batch_size));
    log_alpha_ = Eigen::VectorXf::Constant(1, static_cast<float>(std::log(entropy.alpha_init)));
    alpha_grad_ = Eigen::VectorXf::Zero(1);
    alpha_opt_ = nn::Adam<float>(1, adam);
  }

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    actions.resize(ctx_.act_dim, obs.cols());
    if (sched_.warmup()) {
      offp::uniform_actions(rng, actions);  // SB3 warm-up: action_space.sample()
    } else {
      sac::sample_squashed(actor_.forward(obs, ws_act_), rng, act_eps_, actions, act_logp_);
    }
    if (noise_.active()) {  // SB3 _sample_action: optional noise, then clip to [-1, 1]
      noise_.add_to(actions, rng);
      actions = actions.cwiseMax(-1.0f).cwiseMin(1.0f);
    }
  }

  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    const Mat& out = actor_.forward(obs, ws_greedy_);
    actions = out.topRows(ctx_.act_dim).array().tanh();  // tanh(mean)
  }

  std::optional<PolicyGraph> policy_graph() const override {
    // act_greedy: tanh of the mean rows; the log_std rows are not used
    return network_policy("actor", actor_, PolicyHead::kTanh, ctx_.act_dim);
  }

  void observe(const TransitionBatch& b) override {
    offp::store_transitions(b, buffer_, noise_, sched_);
  }

  bool update(Rng& rng, LearnerMetrics& metrics) override {
    if (sched_.pending == 0) return false;
    const auto steps = sched_.pending;
    Sums s;
    for (std::int64_t k = 0; k < steps; ++k) train_step(rng, s);
    sched_.pending = 0;
    const auto n = static_cast<double>(steps);
    metrics.set("critic_loss", s.critic / n);
    metrics.set("actor_loss", s.actor / n);
    metrics.set("ent_coef", s.alpha / n);
    if (entropy_.auto_alpha) metrics.set("ent_coef_loss", s.alpha_loss / n);
    metrics.set("q_mean", s.q / n);
    metrics.set("n_updates", static_cast<double>(sched_.n_updates));
    return true;
  }

  void visit_state(StateVisitor& v) override {
    visit_mlp(v, "actor", actor_);
    visit_adam(v, "actor_opt", actor_opt_);
    for (int i = 0; i < 2; ++i) {
      const std::string q = "critic" + std::to_string(i + 1);
      visit_mlp(v, q, critics_[i]);
      visit_mlp(v, q + "_target", critic_targets_[i]);
      visit_adam(v, q + "_opt", critic_opts_[i]);
    }
    v.f32("log_ent_coef", log_alpha_.data(), {1});
    visit_adam(v, "ent_coef_opt", alpha_opt_);
    buffer_.visit_state(v, "replay.");
    sched_.visit_state(v, "counters.");
    noise_.visit_state(v, "noise.");
  }

  std::string name() const override { return "sac"; }

 private:
  struct Sums {
    double critic = 0, actor = 0, alpha = 0, alpha_loss = 0, q = 0;
  };

  void train_step(Rng& rng, Sums& sums) {
    const auto& c = cfg_.common;
    const int B = c.batch_size;
    const int A = ctx_.act_dim;
    const float inv_b = 1.0f / static_cast<float>(B);
    ++sched_.n_updates;
    buffer_.sample(B, rng, batch_);

    // 1. Reparameterised actions for the current states (the tape is kept for step 5).
    const Mat& out = actor_.forward_train(batch_.obs, tape_actor_);
    sac::sample_squashed(out, rng, eps_, a_pi_, logp_);

    // 2. Entropy temperature: d/dlog_alpha of -mean(log_alpha (log pi + H_target)).
    const float alpha = std::exp(log_alpha_(0));
    if (entropy_.auto_alpha) {
      const float m = (logp_.array() + static_cast<float>(entropy_.target)).mean();
      sums.alpha_loss += -static_cast<double>(log_alpha_(0)) * m;
      alpha_grad_(0) = -m;
      alpha_opt_.step(log_alpha_, alpha_grad_);
    }
    sums.alpha += alpha;

    // 3. Soft Bellman target, no gradient.
    sac::sample_squashed(actor_.forward(batch_.next_obs, ws_actor_next_), rng, eps_next_, next_a_,
                         next_logp_);
    offp::concat_rows(batch_.next_obs, next_a_, next_sa_);
    target_q_ = critic_targets_[0].forward(next_sa_, ws_critic_target_[0]);
    target_q_ = target_q_.cwiseMin(critic_targets_[1].forward(next_sa_, ws_critic_target_[1]));
    target_q_.array() =
        batch_.rewards.array() + static_cast<float>(c.gamma) * (1.0f - batch_.terminated.array()) *
                                     (target_q_.array() - alpha * next_logp_.array());

    // 4. Twin critics: 0.5 * sum of MSEs.
    offp::concat_rows(batch_.obs, batch_.actions, sa_);
    for (int i = 0; i < 2; ++i) {
      const Mat& q = critics_[i].forward_train(sa_, tape_critic_[i]);
      if (i == 0) sums.q += q.mean();  // Q1 of the replayed (s, a): a diagnostic only
      sums.critic += 0.5 * nn::mse_loss(q, target_q_, loss_grad_);
      loss_grad_ *= 0.5f;
      critics_[i].set_grad(tape_critic_[i], loss_grad_);
      critic_opts_[i].step(critics_[i].params(), critics_[i].grad());
    }

    // 5. Actor: J = mean(alpha log pi(a~|s) - min(Q1, Q2)(s, a~)) through the updated critics.
    offp::concat_rows(batch_.obs, a_pi_, sa_);
    q1_pi_ = critics_[0].forward_train(sa_, tape_critic_[0]);
    const Mat& q2 = critics_[1].forward_train(sa_, tape_critic_[1]);
    double actor_loss = 0.0;
    won_[0].clear();  // keeps its capacity: no allocation
    won_[1].clear();
    for (int b = 0; b < B; ++b) {
      // torch.min picks the first critic on ties; the gradient flows to the chosen one only.
      const bool first = q1_pi_(0, b) <= q2(0, b);
      won_[first ? 0 : 1].push_back(b);
      actor_loss += alpha * logp_(0, b) - (first ? q1_pi_(0, b) : q2(0, b));
    }
    sums.actor += actor_loss / B;
    // dJ/da: each critic back-propagates only the samples where it is the minimum (the
    // other's gradient there is zero), half the products of a full pass through each.
    dlda_.setZero(A, B);
    dq_.setConstant(1, B, -inv_b);  // d(-mean min Q)/dQ of the winner; first n columns used
    for (int i = 0; i < 2; ++i) {
      const auto n = static_cast<Eigen::Index>(won_[i].size());
      critics_[i].add_input_gradient(tape_critic_[i], won_[i], dq_.leftCols(n), ctx_.obs_dim,
                                     dlda_);
    }
    sac::squashed_backward(out, eps_, a_pi_, dlda_, alpha * inv_b, dout_actor_);
    actor_.set_grad(tape_actor_, dout_actor_);
    actor_opt_.step(actor_.params(), actor_.grad());

    // 6. Target critics (SB3 tests gradient_step % interval; rlx counts all updates).
    if (sched_.n_updates % cfg_.target_update_interval == 0) {
      const auto tau = static_cast<float>(c.tau);
      for (int i = 0; i < 2; ++i) nn::polyak_update(critic_targets_[i], critics_[i], tau);
    }
  }

  SacConfig cfg_;
  Entropy entropy_;
  LearnerContext ctx_;
  Mlp<float> actor_;
  Mlp<float> critics_[2], critic_targets_[2];
  nn::Adam<float> actor_opt_, critic_opts_[2], alpha_opt_;
  Eigen::VectorXf log_alpha_, alpha_grad_;
  ReplayBuffer buffer_;
  offp::Schedule sched_;
  offp::ActionNoise noise_;

  // Preallocated per-step buffers; one workspace / tape per network so shapes never change.
  ReplaySample batch_;
  Mlp<float>::Workspace ws_act_, ws_greedy_, ws_actor_next_, ws_critic_target_[2];
  Mlp<float>::Tape tape_actor_, tape_critic_[2];
  Mat act_eps_, act_logp_;
  Mat eps_, a_pi_, logp_, eps_next_, next_a_, next_logp_, next_sa_, sa_, target_q_, loss_grad_;
  Mat q1_pi_, dq_, dlda_, dout_actor_;
  std::vector<Eigen::Index> won_[2];  // step 5: the samples where critic i is the minimum
};

// ent_coef and target_entropy, which need the text and the context.
Entropy read_entropy(const SacConfig& c, const LearnerContext& ctx) {
  Entropy e;
  const std::string& ent = c.ent_coef;
  try {
    if (ent.rfind("auto", 0) == 0) {  // SB3: "auto" or "auto_<init>"
      e.auto_alpha = true;
      if (ent == "auto")
        e.alpha_init = 1.0;
      else if (ent.size() > 5 && ent[4] == '_')
        e.alpha_init = parse_constant(ent.substr(5));
      else
        throw std::invalid_argument(ent);
    } else {
      e.auto_alpha = false;
      e.alpha_init = parse_constant(ent);
    }
  } catch (const std::invalid_argument&) {
    throw ConfigError("learner.ent_coef",
                      "'" + ent +
                          "' is not an entropy coefficient; expected auto, auto_<init> "
                          "(e.g. auto_0.1) or a positive number");
  }
  if (!(e.alpha_init > 0))
    throw ConfigError("learner.ent_coef", "'" + ent + "': the coefficient must be positive");

  const std::string& te = c.target_entropy;
  if (te == "auto") {
    e.target = -static_cast<double>(ctx.act_dim);  // SB3: -prod(action shape)
  } else {
    try {
      e.target = parse_constant(te);
    } catch (const std::invalid_argument&) {
      throw ConfigError("learner.target_entropy", "'" + te + "' is not auto or a number");
    }
  }
  return e;
}

std::unique_ptr<Learner> make_sac(const LearnerConfig& cfg, const LearnerContext& ctx, Rng& rng) {
  offp::check_context("sac", ctx);
  SacConfig c = sac_schema().read(cfg.values, "learner");
  offp::resolve_common(c.common, ctx);
  const Entropy e = read_entropy(c, ctx);
  return std::make_unique<SacLearner>(c, e, ctx, rng);
}

}  // namespace

LearnerSpec sac_spec() {
  LearnerSpec s;
  s.name = "sac";
  s.summary = "Soft Actor-Critic: twin critics, squashed Gaussian actor, auto entropy tuning";
  s.source = "Haarnoja et al. 2018 (arXiv:1812.05905); Stable-Baselines3 SAC defaults";
  s.continuous_actions = true;
  s.on_policy = false;
  s.updates_every = 100;  // an update at (nearly) every env step
  s.params = sac_schema().describe();
  s.make = &make_sac;
  return s;
}

}  // namespace rlx
