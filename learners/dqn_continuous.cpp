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

DqnContinuous::DqnContinuous(const DqnContinuousConfig& cfg, const LearnerContext& ctx, Rng& rng)
    : cfg_(cfg), obs_dim_(ctx.obs_dim), memory_(cfg.buffer_size, ctx.obs_dim, 1) {
  // Input layer = state + action (002 section 3.1: "dimensioned identically to the combined
  // size of the state and action spaces, while the output layer is of size one").
  q_ = nn::Mlp<float>(offp::layer_sizes(ctx.obs_dim + 1, cfg.hidden, 1), cfg.activation,
                      nn::Activation::kLinear);
  q_.init(cfg.init, rng);
  target_ = q_;  // line 1: theta' = theta
  // Keras Adam (beta1 0.9, beta2 0.999, epsilon 1e-7).
  opt_ = nn::Adam<float>(q_.num_params(), nn::AdamConfig{cfg.learning_rate, 0.9, 0.999, 1e-7});
  explore_.assign(static_cast<std::size_t>(ctx.n_envs), 0);
  mb_x_.resize(ctx.obs_dim + 1, cfg.batch_size);
  mb_y_.resize(1, cfg.batch_size);
  curves_.columns = {"train_step", "epoch", "window", "loss", "val_loss"};
}

double DqnContinuous::epsilon() const {
  return std::max(cfg_.epsilon_min, cfg_.epsilon_start * std::pow(cfg_.epsilon_decay,
                                                                  static_cast<double>(episodes_)));
}

void DqnContinuous::argmax(const nn::Mlp<float>& net, const Eigen::Ref<const Eigen::MatrixXf>& obs,
                           Search& s, bool want_q) const {
  const Eigen::Index n = obs.cols();
  const int od = obs_dim_;
  s.input.resize(od + 1, n);
  s.input.topRows(od) = obs;
  auto q_at = [&](const Eigen::VectorXf& a, Eigen::VectorXf& q) {
    s.input.row(od) = a.transpose();
    q = net.forward(s.input, s.ws).row(0).transpose();
  };
  golden_section_max(-1.0f, 1.0f, static_cast<float>(cfg_.golden_tol), n, q_at, s.golden, s.best);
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

std::optional<PolicyGraph> DqnContinuous::policy_graph() const {
  // act_greedy: golden-section search of max_a Q(s, a) over [-1, 1]
  PolicyGraph g = network_policy("q", q_, PolicyHead::kGoldenSection, 1);
  g.golden_tol = static_cast<float>(cfg_.golden_tol);
  return g;
}

void DqnContinuous::observe(const TransitionBatch& b) {
  for (Eigen::Index e = 0; e < b.obs->cols(); ++e) {
    const auto i = static_cast<std::size_t>(e);
    // Line 8: (s, a, R, s') into D.
    memory_.add(b.obs->col(e).data(), b.actions->col(e).data(), (*b.rewards)(e),
                b.next_obs->col(e).data(), (*b.terminated)[i] != 0);
    ++steps_;
    const bool ended = (*b.terminated)[i] || (*b.truncated)[i];
    if (ended) ++episodes_;
    if (cfg_.train_every > 0 ? steps_ % cfg_.train_every == 0 : ended) ++pending_trains_;
  }
}

bool DqnContinuous::update(Rng& rng, LearnerMetrics& metrics) {
  if (pending_trains_ == 0) return false;
  if (memory_.size() < std::max<long>(cfg_.learning_starts, 2)) {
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

void DqnContinuous::select_window(Rng& rng) {
  // The last memory_window experiences (chronological), or a random subset of D
  // (memory_sampling: random; Algorithm 2 line 12).
  const long size = memory_.size();
  const long n = std::min<long>(cfg_.memory_window, size);
  window_.resize(static_cast<std::size_t>(n));
  if (cfg_.memory_sampling == MemorySampling::kLast) {
    const long cap = memory_.capacity();
    for (long i = 0; i < n; ++i)
      window_[static_cast<std::size_t>(i)] = (memory_.pos() - n + i + cap) % cap;
  } else {
    random_permutation(order_, static_cast<int>(size), rng);
    std::copy_n(order_.begin(), n, window_.begin());
  }
  memory_.gather(window_, window_data_);
  fit_x_.resize(obs_dim_ + 1, n);
  fit_x_.topRows(obs_dim_) = window_data_.obs;
  fit_x_.row(obs_dim_) = window_data_.actions.row(0);
}

double DqnContinuous::form_targets() {
  // Once per fit with the target network (lines 13-14, eq. 3.1).
  const Eigen::Index n = fit_x_.cols();
  argmax(target_, window_data_.next_obs, fit_search_, true);  // a* = argmax Q'(s', .), Q'(s', a*)
  const auto gamma = static_cast<float>(cfg_.gamma), alpha = static_cast<float>(cfg_.alpha);
  const bool soft = cfg_.alpha != 1.0;
  fit_y_.resize(n);
  if (soft) fit_y_ = target_.forward(fit_x_, ws_).row(0).transpose();  // Q'(s, a)
  double sum_y = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const float not_terminal = window_data_.terminated(0, i) != 0.0f ? 0.0f : 1.0f;
    const float td_target =
        window_data_.rewards(0, i) + gamma * not_terminal * fit_search_.best_q(i);
    fit_y_(i) = soft ? fit_y_(i) + alpha * (td_target - fit_y_(i)) : td_target;
    sum_y += fit_y_(i);
  }
  return sum_y / static_cast<double>(n);
}

double DqnContinuous::fit(Rng& rng, int& n_train, bool record) {
  // Keras fit(x, y, epochs, batch_size, validation_split, shuffle=True): the last
  // validation_split of the samples (taken before shuffling) are held out; the training
  // part is reshuffled every epoch; the final partial batch is used.
  const auto n = static_cast<int>(fit_x_.cols());
  n_train = std::max(1, static_cast<int>(static_cast<double>(n) * (1.0 - cfg_.validation_split)));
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
      const bool full = nb == cfg_.batch_size;
      auto& tape = full ? tape_ : tape_tail_;
      auto& grad = full ? grad_ : grad_tail_;
      const auto& pred = q_.forward_train(mb_x_.leftCols(nb), tape);
      const float l = nn::compute_loss<float>(cfg_.loss, pred, mb_y_.leftCols(nb), grad);
      q_.set_grad(tape, grad);
      opt_.step(q_.params(), q_.grad());
      epoch_loss += static_cast<double>(l) * nb;  // Keras: sample-weighted mean over the epoch
    }
    if (record) {  // Keras' history: the epoch's loss and val_loss after its last step
      const double row[] = {static_cast<double>(train_steps_ + 1), static_cast<double>(epoch + 1),
                            static_cast<double>(n), epoch_loss / n_train, validation_loss(n_train)};
      curves_.values.insert(curves_.values.end(), std::begin(row), std::end(row));
    }
  }
  return epoch_loss / n_train;
}

double DqnContinuous::validation_loss(int n_train) {
  const auto n = static_cast<int>(fit_x_.cols());
  if (n_train >= n) return std::numeric_limits<double>::quiet_NaN();
  const auto& pred = q_.forward(fit_x_.rightCols(n - n_train), ws_val_);
  return nn::compute_loss<float>(cfg_.loss, pred, fit_y_.tail(n - n_train).transpose(), grad_val_);
}

void DqnContinuous::train_step(Rng& rng, double& loss, double& val_loss, double& mean_target) {
  select_window(rng);
  mean_target = form_targets();
  int n_train = 0;
  const bool record = cfg_.fit_curves_every > 0 && (train_steps_ + 1) % cfg_.fit_curves_every == 0;
  loss = fit(rng, n_train, record);
  // The held-out loss after the fit (Keras' val_loss of the last epoch; a recorded fit has
  // just computed it as its last row's val_loss).
  val_loss = record ? curves_.values.back() : validation_loss(n_train);
  ++train_steps_;
  // Lines 17-18: theta' <- theta every target_update_interval training steps.
  if (train_steps_ % cfg_.target_update_interval == 0) target_.params() = q_.params();
}

void DqnContinuous::visit_state(StateVisitor& v) {
  visit_mlp(v, "q", q_);
  visit_mlp(v, "q_target", target_);
  visit_adam(v, "adam.q", opt_);
  memory_.visit_state_whole_capacity(v, "replay.");
  v.value("dqn_continuous.episodes", episodes_);
  v.value("dqn_continuous.pending_trains", pending_trains_);
  v.value("dqn_continuous.steps", steps_);
  v.value("dqn_continuous.train_steps", train_steps_);
  if (cfg_.fit_curves_every > 0) {
    v.vector("dqn_continuous.fit_curves", curves_.values);
    if (v.loading() && curves_.values.size() % curves_.columns.size() != 0)
      throw std::runtime_error(
          "checkpoint tensor 'dqn_continuous.fit_curves' is not a whole "
          "number of rows");
  }
}

// ===== schema, spec and factory ==============================================================

namespace {

using C = DqnContinuousConfig;

// hidden .. exploration_final_eps: the network, the target rate and the exploration schedule.
void network_options(Schema<C>& s) {
  s.int_list("hidden", &C::hidden, "hidden layer sizes (002 Tables 4.6, 4.12: 2 x 100)", 1, 1e6)
      .choice("activation", &C::activation, offp::activation_words(),
              "hidden activation (002 compares relu, elu, selu): " + nn::activation_names())
      .choice("init", &C::init, offp::init_words(),
              "weight initialiser (002: 'Xavier' = glorot_uniform, Keras' default): " +
                  nn::init_names())
      .number("learning_rate", &C::learning_rate, "",
              "Adam step size (Keras default; the thesis's tables' 'learning rate' is `alpha`)", 0,
              10)
      .number("alpha", &C::alpha, "",
              "rate of eq. 3.1 in the target y = Q'(s,a) + alpha (r + gamma max Q'(s',.) - "
              "Q'(s,a)) (Algorithm 2 line 14); 1 = the plain DQN target. Our reading of 002's "
              "'learning rate' (Tables 4.4, 4.10: 0.1 to 0.9; 4.6: 0.3, 4.12: 0.2), which cannot "
              "be Adam's",
              0, 1)
      .number("gamma", &C::gamma, "", "discount factor (002 Tables 4.6, 4.12: 0.9)", 0, 1)
      .number("exploration_initial_eps", &C::epsilon_start, "",
              "initial exploration rate epsilon (002: 1)", 0, 1)
      .number("exploration_decay", &C::epsilon_decay, "",
              "exponential decay of epsilon per finished episode (002: 0.97 longitudinal, 0.98 "
              "lateral)",
              0, 1)
      .number("exploration_final_eps", &C::epsilon_min, "", "floor of epsilon (002: 0.01)", 0, 1);
}

// buffer_size .. golden_tol: the replay memory, the fit and the greedy search.
void fit_options(Schema<C>& s) {
  s.integer("buffer_size", &C::buffer_size, "replay memory capacity", 1, 1e9, "transitions")
      .integer("memory_window", &C::memory_window,
               "experiences per training step (002: 2000), before the validation split", 2, 1e9)
      .choice("memory_sampling", &C::memory_sampling,
              {{"last", MemorySampling::kLast}, {"random", MemorySampling::kRandom}},
              "last: the most recent memory_window experiences; random: a uniform subset of the "
              "memory without replacement (Algorithm 2 line 12)")
      .integer("learning_starts", &C::learning_starts,
               "experiences in memory before the first training step (earlier ones are skipped)", 0,
               1e9)
      .integer("train_every", &C::train_every,
               "0: one training step per finished episode (Algorithm 2 line 11, the thesis); n > "
               "0: one every n env steps",
               0, 1e9, "env steps")
      .integer("batch_size", &C::batch_size, "minibatch size of the fit (002: 128)", 1, 1e8)
      .integer("epochs", &C::epochs,
               "epochs of each fit (002 Table 4.6: 100 longitudinal; Table 4.12: 200 lateral)", 1,
               1e6)
      .number("validation_split", &C::validation_split, "",
              "fraction of the window held out (the last samples, as Keras) whose loss is "
              "reported as val_loss (002: 0.3)",
              0, 0.99)
      .choice("loss", &C::loss, offp::loss_words(),
              "regression loss of the fit (002: mae): " + nn::loss_names())
      .integer("target_update_interval", &C::target_update_interval,
               "training steps between target copies theta' <- theta (targets of one fit always "
               "use the frozen target network)",
               1, 1e9)
      .number("golden_tol", &C::golden_tol, "normalised action",
              "golden-section stop: bracket width in NORMALISED action units of [-1, 1]; the "
              "thesis's 0.05 N m is 0.05 / tau_max (lateral 0.00625, longitudinal 0.04)",
              1e-6, 2)
      .integer("fit_curves_every", &C::fit_curves_every,
               "0: off; n > 0: record the training loss and the held-out loss after every epoch "
               "of every n-th fit (training steps n, 2n, ...) into fit_curves.csv, as Keras' "
               "fit history (002 Figs. 4.2, 4.8); each recorded epoch costs one forward pass "
               "over the held-out samples",
               0, 1e9, "training steps");
}

std::unique_ptr<Learner> make_dqn_continuous(const LearnerConfig& cfg, const LearnerContext& ctx,
                                             Rng& rng) {
  offp::check_context("dqn_continuous", ctx);
  if (ctx.act_dim != 1)
    throw ConfigError("learner.type",
                      "dqn_continuous maximises Q over ONE action by golden-section search; "
                      "this env has " +
                          std::to_string(ctx.act_dim) + " action dimensions");
  const DqnContinuousConfig c = dqn_continuous_schema().read(cfg.values, "learner");
  return std::make_unique<DqnContinuous>(c, ctx, rng);
}

}  // namespace

Schema<DqnContinuousConfig> dqn_continuous_schema() {
  Schema<C> s("learner dqn_continuous");
  network_options(s);
  fit_options(s);
  // The defaults as rlx has always written them, so resolved configs (and the checkpoints that
  // embed them) of earlier runs stay byte-identical and resumable.
  s.default_for("learning_rate", "1e-3")
      .default_for("alpha", "1.0")
      .default_for("exploration_initial_eps", "1.0");
  return s;
}

LearnerSpec dqn_continuous_spec() {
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
  s.params = dqn_continuous_schema().describe();
  s.make = &make_dqn_continuous;
  return s;
}

}  // namespace rlx
