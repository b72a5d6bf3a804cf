// DQN with the action as a network input (seed 002, Algorithm 2); see dqn_continuous.hpp.
#include "learners/dqn_continuous.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/config_error.hpp"
#include "learners/gaussian_policy.hpp"
#include "learners/off_policy_common.hpp"
#include "learners/specs.hpp"

namespace rlx {

DqnContinuous::DqnContinuous(const DqnContinuousConfig& cfg, Rng& rng) : cfg_(cfg) {
  // Input layer = state + action (002 section 3.1: "dimensioned identically to the combined
  // size of the state and action spaces, while the output layer is of size one").
  q_ = nn::Mlp<float>(offp::layer_sizes(cfg.obs_dim + 1, cfg.hidden, 1), cfg.activation,
                      nn::Activation::kLinear);
  q_.init(cfg.init, rng);
  target_ = q_;  // line 1: theta' = theta
  // Keras Adam (beta1 0.9, beta2 0.999, epsilon 1e-7).
  opt_ = nn::Adam<float>(q_.num_params(), nn::AdamConfig{cfg.learning_rate, 0.9, 0.999, 1e-7});
  const auto n = static_cast<Eigen::Index>(cfg.buffer_size);
  mem_obs_ = Eigen::MatrixXf::Zero(cfg.obs_dim, n);
  mem_next_obs_ = Eigen::MatrixXf::Zero(cfg.obs_dim, n);
  mem_action_ = Eigen::VectorXf::Zero(n);
  mem_reward_ = Eigen::VectorXf::Zero(n);
  mem_terminal_.assign(static_cast<std::size_t>(n), 0);
  explore_.assign(static_cast<std::size_t>(cfg.n_envs), 0);
  mb_x_.resize(cfg.obs_dim + 1, cfg.batch_size);
  mb_y_.resize(1, cfg.batch_size);
}

double DqnContinuous::epsilon() const {
  return std::max(cfg_.epsilon_min, cfg_.epsilon_start * std::pow(cfg_.epsilon_decay,
                                                                  static_cast<double>(episodes_)));
}

void DqnContinuous::argmax(const nn::Mlp<float>& net, const Eigen::Ref<const Eigen::MatrixXf>& obs,
                           Search& s, bool want_q) const {
  const Eigen::Index n = obs.cols();
  const int od = cfg_.obs_dim;
  s.input.resize(od + 1, n);
  s.input.topRows(od) = obs;
  auto q_at = [&](const Eigen::VectorXf& a, Eigen::VectorXf& q) {
    s.input.row(od) = a.transpose();
    q = net.forward(s.input, s.ws).row(0).transpose();
  };
  golden_section_max(-1.0f, 1.0f, cfg_.golden_tol, n, q_at, s.golden, s.best);
  if (want_q) q_at(s.best, s.best_q);
}

void DqnContinuous::act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) {
  const Eigen::Index n = obs.cols();
  actions.resize(1, n);
  explore_.resize(static_cast<std::size_t>(n));
  // epsilon-greedy (002 section 3.1): a uniform number below epsilon explores.
  const double eps = epsilon();
  bool any_greedy = false;
  for (Eigen::Index k = 0; k < n; ++k) {
    const bool explore = rng.uniform01() < eps;
    explore_[static_cast<std::size_t>(k)] = explore;
    if (explore)
      actions(0, k) = static_cast<float>(rng.uniform(-1.0, 1.0));
    else
      any_greedy = true;
  }
  if (!any_greedy) return;
  argmax(q_, obs, act_search_, false);
  for (Eigen::Index k = 0; k < n; ++k)
    if (!explore_[static_cast<std::size_t>(k)]) actions(0, k) = act_search_.best(k);
}

void DqnContinuous::act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) {
  argmax(q_, obs, act_search_, false);
  actions = act_search_.best.transpose();
}

void DqnContinuous::observe(const TransitionBatch& b) {
  for (Eigen::Index e = 0; e < b.obs->cols(); ++e) {
    const auto i = static_cast<std::size_t>(e);
    const auto slot = static_cast<Eigen::Index>(mem_pos_);
    mem_obs_.col(slot) = b.obs->col(e);  // line 8: (s, a, R, s') into D
    mem_next_obs_.col(slot) = b.next_obs->col(e);
    mem_action_(slot) = (*b.actions)(0, e);
    mem_reward_(slot) = (*b.rewards)(e);
    mem_terminal_[static_cast<std::size_t>(slot)] = (*b.terminated)[i];
    mem_pos_ = (mem_pos_ + 1) % cfg_.buffer_size;
    mem_size_ = std::min<std::int64_t>(mem_size_ + 1, cfg_.buffer_size);
    ++steps_;
    const bool ended = (*b.terminated)[i] || (*b.truncated)[i];
    if (ended) ++episodes_;
    if (cfg_.train_every > 0 ? steps_ % cfg_.train_every == 0 : ended) ++pending_trains_;
  }
}

bool DqnContinuous::update(Rng& rng, LearnerMetrics& metrics) {
  if (pending_trains_ == 0) return false;
  if (mem_size_ < std::max<std::int64_t>(cfg_.learning_starts, 2)) {
    pending_trains_ = 0;  // too little data: those training steps are skipped, not deferred
    return false;
  }
  double loss = 0, val_loss = 0, mean_target = 0;
  for (; pending_trains_ > 0; --pending_trains_) train_step(rng, loss, val_loss, mean_target);
  metrics.set("loss", loss);
  metrics.set("val_loss", val_loss);
  metrics.set("mean_target", mean_target);
  metrics.set("epsilon", epsilon());
  metrics.set("train_steps", static_cast<double>(train_steps_));
  return true;
}

void DqnContinuous::train_step(Rng& rng, double& loss, double& val_loss, double& mean_target) {
  // --- select the window: the last memory_window experiences (chronological), or a
  // random subset of D (memory_sampling: random; Algorithm 2 line 12).
  const int size = static_cast<int>(mem_size_);
  const int n = std::min(cfg_.memory_window, size);
  window_.resize(static_cast<std::size_t>(n));
  if (cfg_.sample_last) {
    const auto cap = static_cast<std::int64_t>(cfg_.buffer_size);
    for (int i = 0; i < n; ++i)
      window_[static_cast<std::size_t>(i)] = static_cast<int>((mem_pos_ - n + i + cap) % cap);
  } else {
    random_permutation(order_, size, rng);
    std::copy_n(order_.begin(), n, window_.begin());
  }
  const int od = cfg_.obs_dim;
  fit_x_.resize(od + 1, n);
  fit_next_.resize(od, n);
  fit_y_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int j = window_[static_cast<std::size_t>(i)];
    fit_x_.col(i).head(od) = mem_obs_.col(j);
    fit_x_(od, i) = mem_action_(j);
    fit_next_.col(i) = mem_next_obs_.col(j);
  }
  // --- targets, once per fit with the target network (lines 13-14, eq. 3.1).
  argmax(target_, fit_next_, fit_search_, true);  // a* = argmax Q'(s', .), Q'(s', a*)
  const auto gamma = static_cast<float>(cfg_.gamma), alpha = static_cast<float>(cfg_.alpha);
  const bool soft = cfg_.alpha != 1.0;
  if (soft) fit_y_ = target_.forward(fit_x_, ws_).row(0).transpose();  // Q'(s, a)
  double sum_y = 0;
  for (int i = 0; i < n; ++i) {
    const int j = window_[static_cast<std::size_t>(i)];
    const float not_terminal = mem_terminal_[static_cast<std::size_t>(j)] ? 0.0f : 1.0f;
    const float td_target = mem_reward_(j) + gamma * not_terminal * fit_search_.best_q(i);
    fit_y_(i) = soft ? fit_y_(i) + alpha * (td_target - fit_y_(i)) : td_target;
    sum_y += fit_y_(i);
  }
  mean_target = sum_y / n;
  // --- Keras fit(x, y, epochs, batch_size, validation_split, shuffle=True): the last
  // validation_split of the samples (taken before shuffling) are held out; the training
  // part is reshuffled every epoch; the final partial batch is used.
  const int n_train =
      std::max(1, static_cast<int>(static_cast<double>(n) * (1.0 - cfg_.validation_split)));
  double epoch_loss = 0;
  for (int epoch = 0; epoch < cfg_.epochs; ++epoch) {
    random_permutation(order_, n_train, rng);
    epoch_loss = 0;
    for (int start = 0; start < n_train; start += cfg_.batch_size) {
      const int nb = std::min(cfg_.batch_size, n_train - start);
      for (int k = 0; k < nb; ++k) {
        const int i = order_[static_cast<std::size_t>(start + k)];
        mb_x_.col(k) = fit_x_.col(i);
        mb_y_(0, k) = fit_y_(i);
      }
      // Line 15: minimise loss(Q(s, a), y), y held fixed.
      const auto& pred = q_.forward_train(mb_x_.leftCols(nb), tape_);
      const float l = nn::compute_loss<float>(cfg_.loss, pred, mb_y_.leftCols(nb), grad_);
      q_.zero_grad();
      q_.backward(tape_, grad_);
      opt_.step(q_.params(), q_.grad());
      epoch_loss += static_cast<double>(l) * nb;  // Keras: sample-weighted mean over the epoch
    }
  }
  loss = epoch_loss / n_train;
  // The held-out loss after the fit (Keras' val_loss of the last epoch).
  val_loss = std::numeric_limits<double>::quiet_NaN();
  if (n_train < n) {
    const auto& pred = q_.forward(fit_x_.rightCols(n - n_train), ws_);
    val_loss =
        nn::compute_loss<float>(cfg_.loss, pred, fit_y_.tail(n - n_train).transpose(), grad_);
  }
  ++train_steps_;
  // Lines 17-18: theta' <- theta every target_update_interval training steps.
  if (train_steps_ % cfg_.target_update_interval == 0) target_.params() = q_.params();
}

void DqnContinuous::save(TensorStore& out) const {
  offp::save_mlp(out, "q", q_);
  offp::save_mlp(out, "q_target", target_);
  offp::save_adam(out, "adam.q", opt_);
  const std::int64_t n = cfg_.buffer_size;
  out.put_f32("replay.obs", mem_obs_.data(), {n, cfg_.obs_dim});
  out.put_f32("replay.next_obs", mem_next_obs_.data(), {n, cfg_.obs_dim});
  out.put_f32("replay.action", mem_action_.data(), {n});
  out.put_f32("replay.reward", mem_reward_.data(), {n});
  std::vector<std::int64_t> term(mem_terminal_.begin(), mem_terminal_.end());
  out.put_i64("replay.terminal", term.data(), {n});
  out.put_int("replay.pos", mem_pos_);
  out.put_int("replay.size", mem_size_);
  out.put_int("dqn_continuous.episodes", episodes_);
  out.put_int("dqn_continuous.pending_trains", pending_trains_);
  out.put_int("dqn_continuous.steps", steps_);
  out.put_int("dqn_continuous.train_steps", train_steps_);
}

void DqnContinuous::load(const TensorStore& in) {
  offp::load_mlp(in, "q", q_);
  offp::load_mlp(in, "q_target", target_);
  offp::load_adam(in, "adam.q", opt_);
  const auto n = static_cast<std::size_t>(cfg_.buffer_size);
  const auto od = static_cast<std::size_t>(cfg_.obs_dim);
  in.get_f32("replay.obs", mem_obs_.data(), n * od);
  in.get_f32("replay.next_obs", mem_next_obs_.data(), n * od);
  in.get_f32("replay.action", mem_action_.data(), n);
  in.get_f32("replay.reward", mem_reward_.data(), n);
  std::vector<std::int64_t> term(n);
  in.get_i64("replay.terminal", term.data(), n);
  for (std::size_t i = 0; i < n; ++i) mem_terminal_[i] = static_cast<std::uint8_t>(term[i] != 0);
  mem_pos_ = in.get_int("replay.pos");
  mem_size_ = in.get_int("replay.size");
  if (mem_pos_ < 0 || mem_pos_ >= cfg_.buffer_size || mem_size_ < 0 || mem_size_ > cfg_.buffer_size)
    throw std::runtime_error("checkpoint tensor 'replay.pos' or 'replay.size' is out of range");
  episodes_ = in.get_int("dqn_continuous.episodes");
  pending_trains_ = in.get_int("dqn_continuous.pending_trains");
  steps_ = in.get_int("dqn_continuous.steps");
  train_steps_ = in.get_int("dqn_continuous.train_steps");
}

// ===== spec and factory =====================================================================

namespace {

std::unique_ptr<Learner> make_dqn_continuous(const LearnerConfig& cfg, const LearnerContext& ctx,
                                             Rng& rng) {
  const LearnerSpec spec = dqn_continuous_spec();
  const HyperParams hp(cfg, spec);
  offp::check_context("dqn_continuous", ctx);
  if (ctx.act_dim != 1)
    throw ConfigError("learner.type",
                      "dqn_continuous maximises Q over ONE action by golden-section search; "
                      "this env has " +
                          std::to_string(ctx.act_dim) + " action dimensions");
  DqnContinuousConfig c;
  c.obs_dim = ctx.obs_dim;
  c.n_envs = ctx.n_envs;
  c.hidden = hp.int_list("hidden");
  c.activation =
      keyed("activation", [&] { return nn::activation_from_name(hp.text("activation")); });
  c.init = keyed("init", [&] { return nn::init_from_name(hp.text("init")); });
  c.learning_rate = hp.number("learning_rate");
  c.alpha = hp.number("alpha");
  c.gamma = hp.number("gamma");
  c.epsilon_start = hp.number("exploration_initial_eps");
  c.epsilon_decay = hp.number("exploration_decay");
  c.epsilon_min = hp.number("exploration_final_eps");
  c.buffer_size = hp.integer("buffer_size");
  c.memory_window = static_cast<int>(hp.integer("memory_window"));
  const std::string sampling = hp.text("memory_sampling");
  if (sampling != "last" && sampling != "random")
    throw ConfigError("learner.memory_sampling",
                      "'" + sampling + "' is not a sampling; valid: last, random");
  c.sample_last = sampling == "last";
  c.learning_starts = hp.integer("learning_starts");
  c.train_every = hp.integer("train_every");
  c.batch_size = static_cast<int>(hp.integer("batch_size"));
  c.epochs = static_cast<int>(hp.integer("epochs"));
  c.validation_split = hp.number("validation_split");
  c.loss = keyed("loss", [&] { return nn::loss_from_name(hp.text("loss")); });
  c.target_update_interval = static_cast<int>(hp.integer("target_update_interval"));
  c.golden_tol = static_cast<float>(hp.number("golden_tol"));
  return std::make_unique<DqnContinuous>(c, rng);
}

}  // namespace

LearnerSpec dqn_continuous_spec() {
  using K = HyperParam::Kind;
  LearnerSpec s;
  s.name = "dqn_continuous";
  s.summary =
      "DQN as seed 002 has it: one network Q(s, a) with the action as an input, greedy action "
      "by golden-section search over [-1, 1], epsilon decaying per episode, one Keras-style "
      "fit (epochs, validation split, MAE) on the last experiences after every episode";
  s.source =
      "seed 002 (MEUR thesis) sections 3.1 and 3.4, Algorithm 2, Tables 4.6 and 4.12; Mnih et "
      "al. 2015 (target network)";
  s.continuous_actions = true;
  s.on_policy = false;
  s.params = {
      {"hidden", K::int_list, "[100, 100]", "hidden layer sizes (002 Tables 4.6, 4.12: 2 x 100)", 1,
       1e6},
      {"activation", K::text, "relu",
       "hidden activation (002 compares relu, elu, selu): " + nn::activation_names()},
      {"init", K::text, "glorot_uniform",
       "weight initialiser (002: 'Xavier' = glorot_uniform, Keras' default): " + nn::init_names()},
      {"learning_rate", K::number, "1e-3",
       "Adam step size (Keras default; the thesis's tables' 'learning rate' is `alpha`)", 0, 10},
      {"alpha", K::number, "1.0",
       "rate of eq. 3.1 in the target y = Q'(s,a) + alpha (r + gamma max Q'(s',.) - Q'(s,a)) "
       "(Algorithm 2 line 14); 1 = the plain DQN target. Our reading of 002's 'learning rate' "
       "(Tables 4.4, 4.10: 0.1 to 0.9; 4.6: 0.3, 4.12: 0.2), which cannot be Adam's",
       0, 1},
      {"gamma", K::number, "0.9", "discount factor (002 Tables 4.6, 4.12: 0.9)", 0, 1},
      {"exploration_initial_eps", K::number, "1.0", "initial exploration rate epsilon (002: 1)", 0,
       1},
      {"exploration_decay", K::number, "0.97",
       "exponential decay of epsilon per finished episode (002: 0.97 longitudinal, 0.98 "
       "lateral)",
       0, 1},
      {"exploration_final_eps", K::number, "0.01", "floor of epsilon (002: 0.01)", 0, 1},
      {"buffer_size", K::integer, "100000", "replay memory capacity", 1, 1e9},
      {"memory_window", K::integer, "2000",
       "experiences per training step (002: 2000), before the validation split", 2, 1e9},
      {"memory_sampling", K::text, "last",
       "last: the most recent memory_window experiences; random: a uniform subset of the "
       "memory without replacement (Algorithm 2 line 12)"},
      {"learning_starts", K::integer, "128",
       "experiences in memory before the first training step (earlier ones are skipped)", 0, 1e9},
      {"train_every", K::integer, "0",
       "0: one training step per finished episode (Algorithm 2 line 11, the thesis); n > 0: "
       "one every n env steps",
       0, 1e9},
      {"batch_size", K::integer, "128", "minibatch size of the fit (002: 128)", 1, 1e8},
      {"epochs", K::integer, "100",
       "epochs of each fit (002 Table 4.6: 100 longitudinal; Table 4.12: 200 lateral)", 1, 1e6},
      {"validation_split", K::number, "0.3",
       "fraction of the window held out (the last samples, as Keras) whose loss is reported as "
       "val_loss (002: 0.3)",
       0, 0.99},
      {"loss", K::text, "mae", "regression loss of the fit (002: mae): " + nn::loss_names()},
      {"target_update_interval", K::integer, "1",
       "training steps between target copies theta' <- theta (targets of one fit always use "
       "the frozen target network)",
       1, 1e9},
      {"golden_tol", K::number, "0.05",
       "golden-section stop: bracket width in NORMALISED action units of [-1, 1]; the "
       "thesis's 0.05 N m is 0.05 / tau_max (lateral 0.00625, longitudinal 0.04)",
       1e-6, 2},
  };
  s.make = &make_dqn_continuous;
  return s;
}

}  // namespace rlx
