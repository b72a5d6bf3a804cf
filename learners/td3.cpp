// TD3 / DDPG, following Stable-Baselines3's td3.py (DDPG is td3.py with policy_delay=1,
// n_critics=1, target_noise_clip=0) and CleanRL's td3_continuous_action.py for the layout.
//
// Per gradient step (TD3 Algorithm 1):
//   a'  = clip(pi'(s') + clip(N(0, sigma~), -c, c), -1, 1)          target policy smoothing (14)
//   y   = r + gamma (1 - terminated) min_i Q'_i(s', a')             clipped double Q (10)
//   each critic: minimise loss(Q_i(s, a), y)      (SB3: sum over critics of the MSE)
//   every policy_delay steps: actor maximises Q_1(s, pi(s)) (deterministic policy gradient,
//   Silver et al. 2014): dL/dtheta = -(1/B) sum_b dQ_1/da|_{a = pi(s_b)} dpi/dtheta, with dQ/da
//   from the critic's input gradient; then Polyak-average every target network (SB3 updates
//   the targets inside the delayed branch too).
#include "learners/td3.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "core/config_error.hpp"
#include "core/learn/policy_graph.hpp"
#include "core/learn/replay_buffer.hpp"
#include "core/nn/param_ops.hpp"
#include "learners/specs.hpp"

namespace rlx {
namespace {

using Mat = Eigen::MatrixXf;
using nn::Mlp;

class DeterministicActorCritic final : public Learner {
 public:
  DeterministicActorCritic(std::string name, const Td3Config& cfg, const LearnerContext& ctx,
                           Rng& rng)
      : name_(std::move(name)),
        cfg_(cfg),
        ctx_(ctx),
        buffer_(cfg.ac.common.buffer_size, ctx.obs_dim, ctx.act_dim),
        sched_(offp::schedule_of(cfg.ac.common)),
        noise_(cfg.ac.common.noise, ctx.act_dim, ctx.n_envs) {
    const DdpgConfig& ac = cfg.ac;
    const auto& c = ac.common;
    const auto& actor_hidden = ac.actor_hidden.empty() ? c.hidden : ac.actor_hidden;
    const auto& critic_hidden = ac.critic_hidden.empty() ? c.hidden : ac.critic_hidden;
    const double actor_lr = ac.actor_learning_rate > 0 ? ac.actor_learning_rate : c.learning_rate;
    const double critic_lr =
        ac.critic_learning_rate > 0 ? ac.critic_learning_rate : c.learning_rate;
    // SB3 Actor: mlp(obs) -> act_dim with a tanh output (squashes to [-1, 1]).
    actor_ = Mlp<float>(offp::layer_sizes(ctx.obs_dim, actor_hidden, ctx.act_dim), c.activation,
                        nn::Activation::kTanh);
    actor_.init(c.init, rng);
    actor_target_ = actor_;
    actor_opt_ = nn::Adam<float>(actor_.num_params(), {.lr = actor_lr});
    for (int i = 0; i < cfg.n_critics; ++i) {
      // SB3 ContinuousCritic: each q-net is mlp([obs, action]) -> 1, linear output.
      Mlp<float> q(offp::layer_sizes(ctx.obs_dim + ctx.act_dim, critic_hidden, 1), c.activation,
                   nn::Activation::kLinear);
      q.init(c.init, rng);
      critics_.push_back(q);
      critic_targets_.push_back(q);
      critic_opts_.emplace_back(q.num_params(), nn::AdamConfig{.lr = critic_lr});
    }
    tape_critic_.resize(critics_.size());
    ws_critic_target_.resize(critics_.size());
  }

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    actions.resize(ctx_.act_dim, obs.cols());
    if (sched_.warmup()) {
      offp::uniform_actions(rng, actions);  // SB3 warm-up: action_space.sample()
    } else {
      actions = actor_.forward(obs, ws_act_);
    }
    // SB3 _sample_action adds the noise in warm-up too, then clips to the action box.
    if (noise_.active()) {
      noise_.add_to(actions, rng);
      actions = actions.cwiseMax(-1.0f).cwiseMin(1.0f);
    }
  }

  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    actions = actor_.forward(obs, ws_greedy_);
  }

  std::optional<PolicyGraph> policy_graph() const override {
    // act_greedy: the actor's output, whose last layer is tanh
    return network_policy("actor", actor_, PolicyHead::kIdentity, ctx_.act_dim);
  }

  void observe(const TransitionBatch& b) override {
    offp::store_transitions(b, buffer_, noise_, sched_);
  }

  bool update(Rng& rng, LearnerMetrics& metrics) override {
    if (sched_.pending == 0) return false;
    const auto steps = sched_.pending;
    double critic_loss = 0.0, actor_loss = 0.0;
    q_sum_ = 0.0;
    long actor_steps = 0;
    for (std::int64_t k = 0; k < steps; ++k) train_step(rng, critic_loss, actor_loss, actor_steps);
    sched_.pending = 0;
    metrics.set("critic_loss", critic_loss / static_cast<double>(steps));
    if (actor_steps > 0) metrics.set("actor_loss", actor_loss / static_cast<double>(actor_steps));
    metrics.set("q_mean", q_sum_ / static_cast<double>(steps));
    metrics.set("n_updates", static_cast<double>(sched_.n_updates));
    return true;
  }

  void visit_state(StateVisitor& v) override {
    visit_mlp(v, "actor", actor_);
    visit_mlp(v, "actor_target", actor_target_);
    visit_adam(v, "actor_opt", actor_opt_);
    for (std::size_t i = 0; i < critics_.size(); ++i) {
      const std::string q = "critic" + std::to_string(i + 1);
      visit_mlp(v, q, critics_[i]);
      visit_mlp(v, q + "_target", critic_targets_[i]);
      visit_adam(v, q + "_opt", critic_opts_[i]);
    }
    buffer_.visit_state(v, "replay.");
    sched_.visit_state(v, "counters.");
    noise_.visit_state(v, "noise.");
  }

  std::string name() const override { return name_; }

 private:
  double q_sum_ = 0.0;  // sum of mean Q1 over this update's gradient steps (not state)

  void train_step(Rng& rng, double& critic_loss, double& actor_loss, long& actor_steps) {
    const auto& c = cfg_.ac.common;
    const int B = c.batch_size;
    ++sched_.n_updates;
    buffer_.sample(B, rng, batch_);

    // ---- Critic target (no gradient): TD3 eqs. (14)-(15).
    next_actions_ = actor_target_.forward(batch_.next_obs, ws_actor_target_);
    if (cfg_.target_policy_noise > 0 && cfg_.target_noise_clip > 0) {
      const float clip = static_cast<float>(cfg_.target_noise_clip);
      for (Eigen::Index k = 0; k < next_actions_.size(); ++k) {
        const float eps = static_cast<float>(rng.normal(0.0, cfg_.target_policy_noise));
        next_actions_(k) = std::clamp(next_actions_(k) + std::clamp(eps, -clip, clip), -1.0f, 1.0f);
      }
    }
    offp::concat_rows(batch_.next_obs, next_actions_, next_sa_);
    target_q_ = critic_targets_[0].forward(next_sa_, ws_critic_target_[0]);
    for (std::size_t i = 1; i < critics_.size(); ++i)
      target_q_ = target_q_.cwiseMin(critic_targets_[i].forward(next_sa_, ws_critic_target_[i]));
    const auto gamma = static_cast<float>(c.gamma);
    target_q_.array() =
        batch_.rewards.array() + gamma * (1.0f - batch_.terminated.array()) * target_q_.array();

    // ---- Critic regression on the stored (s, a).
    offp::concat_rows(batch_.obs, batch_.actions, sa_);
    double loss = 0.0;
    for (std::size_t i = 0; i < critics_.size(); ++i) {
      const Mat& q = critics_[i].forward_train(sa_, tape_critic_[i]);
      if (i == 0) q_sum_ += q.mean();  // Q1 of the replayed (s, a): a diagnostic only
      loss += nn::compute_loss(cfg_.ac.critic_loss, q, target_q_, loss_grad_);
      critics_[i].set_grad(tape_critic_[i], loss_grad_);
      critic_opts_[i].step(critics_[i].params(), critics_[i].grad());
    }
    critic_loss += loss;

    // ---- Delayed policy update and target tracking (TD3 Algorithm 1, "if t mod d").
    if (sched_.n_updates % cfg_.policy_delay != 0) return;
    const Mat& a = actor_.forward_train(batch_.obs, tape_actor_);
    offp::concat_rows(batch_.obs, a, sa_);
    const Mat& q = critics_[0].forward_train(sa_, tape_critic_[0]);  // SB3 q1_forward
    actor_loss += -static_cast<double>(q.mean());
    ++actor_steps;
    dq_.setConstant(1, B, -1.0f / static_cast<float>(B));              // d(-mean Q)/dQ
    const Mat& dx = critics_[0].backward_input(tape_critic_[0], dq_);  // critic frozen
    actor_.set_grad(tape_actor_, dx.bottomRows(ctx_.act_dim));         // dQ/da rows of dQ/d[s; a]
    actor_opt_.step(actor_.params(), actor_.grad());
    const auto tau = static_cast<float>(c.tau);
    for (std::size_t i = 0; i < critics_.size(); ++i)
      nn::polyak_update(critic_targets_[i], critics_[i], tau);
    nn::polyak_update(actor_target_, actor_, tau);
  }

  std::string name_;
  Td3Config cfg_;
  LearnerContext ctx_;
  Mlp<float> actor_, actor_target_;
  std::vector<Mlp<float>> critics_, critic_targets_;
  nn::Adam<float> actor_opt_;
  std::vector<nn::Adam<float>> critic_opts_;
  ReplayBuffer buffer_;
  offp::Schedule sched_;
  offp::ActionNoise noise_;

  // Preallocated per-step buffers (each network keeps its own workspace/tape so no shape
  // change ever reallocates).
  ReplaySample batch_;
  Mlp<float>::Workspace ws_act_, ws_greedy_, ws_actor_target_;
  std::vector<Mlp<float>::Workspace> ws_critic_target_;
  Mlp<float>::Tape tape_actor_;
  std::vector<Mlp<float>::Tape> tape_critic_;
  Mat next_actions_, next_sa_, sa_, target_q_, loss_grad_, dq_;
};

std::unique_ptr<Learner> make_td3(const LearnerConfig& cfg, const LearnerContext& ctx, Rng& rng) {
  offp::check_context("td3", ctx);
  Td3Config c = td3_schema().read(cfg.values, "learner");
  offp::resolve_common(c.ac.common, ctx);
  return make_td3_learner("td3", c, ctx, rng);
}

}  // namespace

std::unique_ptr<Learner> make_td3_learner(const std::string& name, const Td3Config& cfg,
                                          const LearnerContext& ctx, Rng& rng) {
  if (cfg.n_critics < 1) throw std::invalid_argument("td3: n_critics must be >= 1");
  if (cfg.policy_delay < 1) throw std::invalid_argument("td3: policy_delay must be >= 1");
  return std::make_unique<DeterministicActorCritic>(name, cfg, ctx, rng);
}

Schema<DdpgConfig> ddpg_schema(const std::string& owner) {
  using C = DdpgConfig;
  Schema<C> s(owner);
  s.include(offp::common_schema(), &C::common)
      .int_list("actor_hidden", &C::actor_hidden, "actor hidden sizes; [] = hidden", 1, 1e6)
      .int_list("critic_hidden", &C::critic_hidden, "critic hidden sizes; [] = hidden", 1, 1e6)
      .number("actor_learning_rate", &C::actor_learning_rate, "",
              "actor Adam step size; 0 = learning_rate", 0, 1)
      .number("critic_learning_rate", &C::critic_learning_rate, "",
              "critic Adam step size; 0 = learning_rate", 0, 1)
      .choice("critic_loss", &C::critic_loss, offp::loss_words(),
              "critic regression loss: " + nn::loss_names())
      .default_for("learning_rate", "1e-3")
      .default_for("hidden", "[400, 300]");
  return s;
}

Schema<Td3Config> td3_schema() {
  using C = Td3Config;
  Schema<C> s("learner td3");
  s.include(ddpg_schema("learner td3"), &C::ac)
      .integer("n_critics", &C::n_critics, "number of Q networks (min over them)", 1, 16)
      .integer("policy_delay", &C::policy_delay, "critic updates per actor and target update", 1,
               1e9)
      .number("target_policy_noise", &C::target_policy_noise, "",
              "std of the target policy smoothing noise (0 = off)", 0, 1e3)
      .number("target_noise_clip", &C::target_noise_clip, "",
              "clip of the target policy smoothing noise", 0, 1e3)
      // include() takes the options, not the defaults ddpg_schema() set.
      .default_for("learning_rate", "1e-3")
      .default_for("hidden", "[400, 300]");
  return s;
}

LearnerSpec td3_spec() {
  LearnerSpec s;
  s.name = "td3";
  s.summary = "Twin Delayed DDPG: clipped double Q, delayed policy updates, target smoothing";
  s.source = "Fujimoto et al. 2018 (arXiv:1802.09477); Stable-Baselines3 TD3 defaults";
  s.continuous_actions = true;
  s.on_policy = false;
  s.updates_every = 100;  // an update at (nearly) every env step
  s.params = td3_schema().describe();
  s.make = &make_td3;
  return s;
}

}  // namespace rlx
