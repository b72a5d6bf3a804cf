// DQN, following Stable-Baselines3's dqn.py (train() and _on_step()) and CleanRL's dqn.py for
// the layout. Per gradient step (Mnih et al. 2015, Algorithm 1):
//   y = r + gamma (1 - terminated) max_a' Q_target(s', a')                         (DQN)
//   y = r + gamma (1 - terminated) Q_target(s', argmax_a' Q(s', a'))          (double DQN)
//   minimise huber(Q(s, a), y) (SB3 F.smooth_l1_loss, the mean over the batch),
//   clip the gradient's global norm to max_grad_norm, one Adam step.
// Collection as SB3's OffPolicyAlgorithm: uniform random actions while num_timesteps <
// learning_starts, then epsilon-greedy; every train_freq env steps (per env), once
// num_timesteps > learning_starts, gradient_steps updates. The target network tracks the
// online one every target_update_interval / n_envs env steps (SB3 _on_step:
// polyak_update(q_net, q_net_target, tau), a hard copy at tau = 1), counted in ENV steps, not
// gradient steps, so with RL Zoo's train_freq 256 / gradient_steps 128 / interval 10 the
// target is the online net as it stood at the start of each training phase.
#include "learners/dqn.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/config_error.hpp"
#include "core/learn/policy_graph.hpp"
#include "core/learn/replay_buffer.hpp"
#include "core/nn/mlp_store.hpp"
#include "core/nn/optim.hpp"
#include "core/nn/param_ops.hpp"
#include "learners/off_policy_common.hpp"
#include "learners/specs.hpp"

namespace rlx {
namespace {

using Mat = Eigen::MatrixXf;
using nn::Mlp;

class Dqn final : public Learner {
 public:
  Dqn(const DqnConfig& cfg, const LearnerContext& ctx, Rng& rng)
      : cfg_(cfg), ctx_(ctx), buffer_(cfg.buffer_size, ctx.obs_dim, 1) {
    sched_.learning_starts = cfg.learning_starts;
    sched_.train_freq = cfg.train_freq;
    sched_.gradient_steps = cfg.gradient_steps;
    target_every_ = std::max<long>(cfg.target_update_interval / ctx.n_envs, 1);
    // SB3 QNetwork: mlp(obs) -> n_actions, linear output.
    q_net_ = Mlp<float>(offp::layer_sizes(ctx.obs_dim, cfg.hidden, ctx.n_actions), cfg.activation,
                        nn::Activation::kLinear);
    q_net_.init(cfg.init, rng);
    q_target_ = q_net_;
    opt_ = nn::Adam<float>(q_net_.num_params(), {.lr = cfg.learning_rate});
    // Per-step buffers, sized once.
    target_.resize(1, cfg.batch_size);
    q_taken_.resize(1, cfg.batch_size);
    dq_.resize(ctx.n_actions, cfg.batch_size);
    action_.resize(cfg.batch_size);
  }

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    actions.resize(1, obs.cols());
    const auto n = static_cast<std::uint64_t>(ctx_.n_actions);
    if (sched_.warmup()) {  // SB3 warm-up: action_space.sample()
      for (Eigen::Index j = 0; j < obs.cols(); ++j)
        actions(0, j) = static_cast<float>(rng.uniform_index(n));
      return;
    }
    // SB3 DQN.predict: with probability epsilon a random action (drawn per env here; SB3
    // draws once for all envs, the same thing for one env), else argmax_a Q(s, a).
    const double eps = cfg_.epsilon.value(sched_.num_timesteps, episodes_);
    const Mat& q = q_net_.forward(obs, ws_act_);
    for (Eigen::Index j = 0; j < obs.cols(); ++j) {
      if (rng.uniform01() < eps) {
        actions(0, j) = static_cast<float>(rng.uniform_index(n));
      } else {
        Eigen::Index best = 0;
        q.col(j).maxCoeff(&best);
        actions(0, j) = static_cast<float>(best);
      }
    }
  }

  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    actions.resize(1, obs.cols());
    const Mat& q = q_net_.forward(obs, ws_greedy_);
    for (Eigen::Index j = 0; j < obs.cols(); ++j) {
      Eigen::Index best = 0;
      q.col(j).maxCoeff(&best);
      actions(0, j) = static_cast<float>(best);
    }
  }

  std::optional<PolicyGraph> policy_graph() const override {
    // act_greedy: the first index of the largest Q
    return network_policy("q_net", q_net_, PolicyHead::kArgmax, ctx_.n_actions);
  }

  void observe(const TransitionBatch& b) override {
    const auto n = b.obs->cols();
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto k = static_cast<std::size_t>(j);
      // The action INDEX goes into the buffer's action column; a time limit is stored as a
      // non-terminal transition (SB3 handle_timeout_termination).
      buffer_.add(b.obs->col(j).data(), b.actions->col(j).data(), (*b.rewards)(j),
                  b.next_obs->col(j).data(), (*b.terminated)[k] != 0);
      if ((*b.terminated)[k] || (*b.truncated)[k]) ++episodes_;
    }
    sched_.on_observe(static_cast<int>(n));
    // SB3 _on_step, after every env step (before the training phase that may follow).
    if (sched_.n_calls % target_every_ == 0) {
      if (cfg_.tau == 1.0)
        q_target_.params() = q_net_.params();  // hard update (what polyak at tau 1 rounds to)
      else
        nn::polyak_update(q_target_, q_net_, static_cast<float>(cfg_.tau));
    }
  }

  bool update(Rng& rng, LearnerMetrics& metrics) override {
    if (sched_.pending == 0) return false;
    const auto steps = sched_.pending;
    double loss = 0.0, q_mean = 0.0, grad_norm = 0.0;
    for (std::int64_t k = 0; k < steps; ++k) train_step(rng, loss, q_mean, grad_norm);
    sched_.pending = 0;
    const auto s = static_cast<double>(steps);
    metrics.set("loss", loss / s);
    metrics.set("q_mean", q_mean / s);
    metrics.set("grad_norm", grad_norm / s);
    metrics.set("epsilon", cfg_.epsilon.value(sched_.num_timesteps, episodes_));
    metrics.set("n_updates", static_cast<double>(sched_.n_updates));
    return true;
  }

  void visit_state(StateVisitor& v) override {
    visit_mlp(v, "q_net", q_net_);
    visit_mlp(v, "q_net_target", q_target_);
    visit_adam(v, "q_net_opt", opt_);
    buffer_.visit_state(v, "replay.");
    sched_.visit_state(v, "counters.");
    v.value("counters.episodes", episodes_);
  }

  std::string name() const override { return "dqn"; }

 private:
  void train_step(Rng& rng, double& loss_sum, double& q_sum, double& norm_sum) {
    const int B = cfg_.batch_size;
    ++sched_.n_updates;
    buffer_.sample(B, rng, batch_);

    // ---- TD target (no gradient).
    const Mat& next_q_target = q_target_.forward(batch_.next_obs, ws_target_);
    if (cfg_.double_q) {
      // van Hasselt et al. 2016 eq. (4): the online net picks a', the target net values it.
      const Mat& next_q_online = q_net_.forward(batch_.next_obs, ws_next_online_);
      for (int b = 0; b < B; ++b) {
        Eigen::Index best = 0;
        next_q_online.col(b).maxCoeff(&best);
        target_(0, b) = next_q_target(best, b);
      }
    } else {
      target_ = next_q_target.colwise().maxCoeff();
    }
    const auto gamma = static_cast<float>(cfg_.gamma);
    target_.array() =
        batch_.rewards.array() + (1.0f - batch_.terminated.array()) * gamma * target_.array();

    // ---- Q(s, a) for the stored action: th.gather(q_net(s), 1, a).
    const Mat& q_all = q_net_.forward_train(batch_.obs, tape_);
    for (int b = 0; b < B; ++b) {
      action_[b] = static_cast<Eigen::Index>(batch_.actions(0, b));
      q_taken_(0, b) = q_all(action_[b], b);
    }
    loss_sum += nn::compute_loss(cfg_.loss, q_taken_, target_, loss_grad_);
    q_sum += static_cast<double>(q_taken_.mean());

    // dL/dQ(s, .) is dL/dQ(s, a) in the taken action's row and 0 elsewhere.
    dq_.setZero();
    for (int b = 0; b < B; ++b) dq_(action_[b], b) = loss_grad_(0, b);
    q_net_.set_grad(tape_, dq_);
    norm_sum += nn::clip_grad_norm(q_net_.grad(), static_cast<float>(cfg_.max_grad_norm));
    opt_.step(q_net_.params(), q_net_.grad());
  }

 private:
  DqnConfig cfg_;
  LearnerContext ctx_;
  Mlp<float> q_net_, q_target_;
  nn::Adam<float> opt_;
  ReplayBuffer buffer_;
  offp::Schedule sched_;
  long target_every_ = 1;
  std::int64_t episodes_ = 0;  // finished training episodes (exponential epsilon schedule)

  ReplaySample batch_;
  Mlp<float>::Workspace ws_act_, ws_greedy_, ws_target_, ws_next_online_;
  Mlp<float>::Tape tape_;
  Mat target_, q_taken_, loss_grad_, dq_;
  Eigen::Matrix<Eigen::Index, Eigen::Dynamic, 1> action_;
};

std::unique_ptr<Learner> make_dqn(const LearnerConfig& cfg, const LearnerContext& ctx, Rng& rng) {
  DqnConfig c = dqn_schema().read(cfg.values, "learner");
  tabular::finish_epsilon(c.epsilon, ctx);
  return make_dqn_learner(c, ctx, rng);
}

}  // namespace

std::unique_ptr<Learner> make_dqn_learner(const DqnConfig& cfg, const LearnerContext& ctx,
                                          Rng& rng) {
  if (ctx.n_actions < 1)
    throw ConfigError("learner.type", "dqn needs a discrete action set (env.actions)");
  if (ctx.obs_dim < 1 || ctx.n_envs < 1)
    throw std::invalid_argument("dqn: obs_dim and n_envs must be >= 1");
  return std::make_unique<Dqn>(cfg, ctx, rng);
}

Schema<DqnConfig> dqn_schema() {
  using C = DqnConfig;
  Schema<C> s("learner dqn");
  s.number("learning_rate", &C::learning_rate, "", "Adam step size", 0, 1);
  offp::replay_options(s).number(
      "tau", &C::tau, "", "target update coefficient: 1 = hard copy, < 1 = Polyak averaging", 0, 1);
  offp::schedule_options(s)
      .integer("target_update_interval", &C::target_update_interval,
               "env steps between target updates (SB3: divided by n_envs)", 1, 1e12, "env steps")
      .number("max_grad_norm", &C::max_grad_norm, "", "clip of the gradient's global L2 norm",
              1e-12, 1e12)
      .int_list("hidden", &C::hidden, "hidden layer sizes of the Q network", 1, 1e6);
  offp::network_choice_options(s)
      .choice("loss", &C::loss, offp::loss_words(),
              "TD regression loss (SB3: smooth_l1 = huber at delta 1): " + nn::loss_names())
      .boolean("double_q", &C::double_q,
               "double DQN: the online net chooses a', the target net evaluates it")
      .include(tabular::epsilon_schema(), &C::epsilon)
      // The defaults as rlx has always written them, so resolved configs (and the checkpoints
      // that embed them) of earlier runs stay byte-identical and resumable.
      .default_for("learning_rate", "1e-4")
      .default_for("tau", "1.0")
      .default_for("exploration_initial_eps", "1.0");
  return s;
}

LearnerSpec dqn_spec() {
  LearnerSpec s;
  s.name = "dqn";
  s.summary =
      "Deep Q-Network for a discrete action set: replay, target network, epsilon-greedy, "
      "optional double DQN";
  s.source =
      "Mnih et al. 2015 (Nature 518); van Hasselt et al. 2016 (double DQN); "
      "Stable-Baselines3 DQN defaults";
  s.continuous_actions = false;
  s.on_policy = false;
  s.updates_every = 100;  // an update at (nearly) every env step
  s.params = dqn_schema().describe();
  s.make = &make_dqn;
  return s;
}

}  // namespace rlx
