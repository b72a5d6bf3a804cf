#include "learners/tabular.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/config_error.hpp"
#include "learners/number_list.hpp"

namespace rlx::tabular {

double EpsilonSchedule::value(std::int64_t num_timesteps, std::int64_t episodes) const {
  if (kind == EpsilonKind::kExponentialPerEpisode)
    return std::max(final_eps, initial * std::pow(decay, static_cast<double>(episodes)));
  // SB3: progress_remaining = 1 - num_timesteps / total_timesteps, and get_linear_fn(start,
  // end, end_fraction) evaluated at 1 - progress_remaining.
  const double progress = static_cast<double>(num_timesteps) / static_cast<double>(total_steps);
  if (progress > fraction) return final_eps;
  return initial + progress * (final_eps - initial) / fraction;
}

Schema<EpsilonSchedule> epsilon_schema() {
  using E = EpsilonSchedule;
  Schema<E> s("epsilon schedule");
  s.choice("exploration_schedule", &E::kind,
           {{"linear", EpsilonKind::kLinear},
            {"exponential_per_episode", EpsilonKind::kExponentialPerEpisode}},
           "epsilon schedule: linear (SB3, over exploration_fraction of the budget) or "
           "exponential_per_episode (eps = max(final, initial * decay^episodes))");
  s.number("exploration_initial_eps", &E::initial, "", "epsilon at the start", 0, 1);
  s.number("exploration_final_eps", &E::final_eps, "",
           "epsilon at the end of the linear schedule / floor of the exponential one", 0, 1);
  s.number("exploration_fraction", &E::fraction, "",
           "linear: share of the training budget over which epsilon falls", 1e-12, 1);
  s.number("exploration_decay", &E::decay, "",
           "exponential_per_episode: factor applied per finished training episode", 0, 1);
  return s;
}

void finish_epsilon(EpsilonSchedule& e, const LearnerContext& ctx) {
  e.total_steps = ctx.total_steps;
  if (e.kind == EpsilonKind::kLinear && ctx.total_steps <= 0)
    throw ConfigError("learner.exploration_schedule",
                      "the linear schedule needs the training budget (train.steps > 0)");
}

namespace {
constexpr long kMaxCells = 100'000'000;
}  // namespace

Discretiser::Discretiser(std::vector<int> bins, std::vector<double> low, std::vector<double> high)
    : bins_(std::move(bins)), low_(std::move(low)), high_(std::move(high)) {
  if (low_.size() != bins_.size() || high_.size() != bins_.size())
    throw std::invalid_argument(fmt::format("discretiser: {} bins, {} low, {} high: sizes differ",
                                            bins_.size(), low_.size(), high_.size()));
  n_cells_ = 1;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    if (bins_[i] < 1) throw std::invalid_argument("discretiser: bins must be >= 1");
    if (!(low_[i] < high_[i]))
      throw std::invalid_argument(
          fmt::format("discretiser: dimension {}: low {} must be < high {}", i, low_[i], high_[i]));
    n_cells_ *= bins_[i];
    if (n_cells_ > kMaxCells)  // checked per factor: the product cannot overflow first
      throw ConfigError("learner.bins",
                        fmt::format("bins [{}] make more than 1e8 cells, the limit (a Q "
                                    "table of 1e8 cells takes 800 MB per action); use fewer bins",
                                    fmt::join(bins_, ", ")));
  }
}

int Discretiser::cell(int dim, double value) const {
  const auto d = static_cast<std::size_t>(dim);
  const int n = bins_[d];
  if (n == 1) return 0;
  // floor((v - low) / width); NaN and the outside fall to the edge cells.
  const double scaled = (value - low_[d]) / (high_[d] - low_[d]) * n;
  if (!(scaled >= 0.0)) return 0;
  if (scaled >= n) return n - 1;
  return std::min(static_cast<int>(scaled), n - 1);
}

long Discretiser::row(const float* obs) const {
  long r = 0;
  for (int i = 0; i < dims(); ++i) r = r * bins_[static_cast<std::size_t>(i)] + cell(i, obs[i]);
  return r;
}

int greedy(const QTable& q, long row) {
  int best = 0;
  for (int a = 1; a < q.cols(); ++a)
    if (q(row, a) > q(row, best)) best = a;
  return best;
}

int epsilon_greedy(const QTable& q, long row, double eps, Rng& rng) {
  if (rng.uniform01() < eps)
    return static_cast<int>(rng.uniform_index(static_cast<std::uint64_t>(q.cols())));
  return greedy(q, row);
}

void visit_table(StateVisitor& v, const std::string& name, QTable& q) {
  v.f64(name, q.data(), {q.rows(), q.cols()});
}

void record(const TransitionBatch& b, const Discretiser& d, std::vector<Transition>& out) {
  for (Eigen::Index j = 0; j < b.obs->cols(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    Transition t;
    t.row = d.row(b.obs->col(j).data());
    t.next_row = d.row(b.next_obs->col(j).data());
    t.action = static_cast<int>((*b.actions)(0, j));
    t.env = static_cast<int>(j);
    t.reward = (*b.rewards)(j);
    t.terminated = (*b.terminated)[k] != 0;
    t.truncated = (*b.truncated)[k] != 0;
    out.push_back(t);
  }
}

void visit_transitions(StateVisitor& v, const std::string& name, std::vector<Transition>& t) {
  std::vector<double> flat;
  if (v.loading()) {
    v.vector(name, flat);  // [k, 7]: k is whatever was saved
    if (flat.size() % 7 != 0)
      throw std::runtime_error("checkpoint tensor '" + name + "' must have shape [k, 7]");
    t.clear();
    for (std::size_t i = 0; i < flat.size(); i += 7) {
      Transition x;
      x.row = static_cast<long>(flat[i]);
      x.next_row = static_cast<long>(flat[i + 1]);
      x.action = static_cast<int>(flat[i + 2]);
      x.env = static_cast<int>(flat[i + 3]);
      x.reward = flat[i + 4];
      x.terminated = flat[i + 5] != 0.0;
      x.truncated = flat[i + 6] != 0.0;
      t.push_back(x);
    }
    return;
  }
  for (const Transition& x : t)
    flat.insert(flat.end(), {static_cast<double>(x.row), static_cast<double>(x.next_row),
                             static_cast<double>(x.action), static_cast<double>(x.env), x.reward,
                             x.terminated ? 1.0 : 0.0, x.truncated ? 1.0 : 0.0});
  double none = 0.0;  // a valid pointer for an empty list
  v.f64(name, flat.empty() ? &none : flat.data(), {static_cast<std::int64_t>(t.size()), 7});
}

Schema<TabularConfig> tabular_schema(const std::string& owner) {
  using C = TabularConfig;
  Schema<C> s(owner);
  s.int_list("bins", &C::bins,
             "cells per observation dimension (one entry per observation; 1 = ignore it)", 1, 1e6);
  s.text("low", &C::low,
         "lower edge of the discretised range per observation dimension, e.g. [-2.4, -3, -0.21, "
         "-3.5] (constant expressions allowed); values below fall in the first cell");
  s.text("high", &C::high,
         "upper edge per observation dimension; values above fall in the last cell");
  s.number("learning_rate", &C::learning_rate, "", "step size alpha of the TD update", 0, 1);
  s.number("learning_rate_final", &C::learning_rate_final, "", "floor of the decaying step size", 0,
           1);
  s.number("learning_rate_decay", &C::learning_rate_decay, "",
           "step size factor per finished episode: alpha = max(final, alpha0 decay^episodes)", 0,
           1);
  s.number("gamma", &C::gamma, "", "discount factor", 0, 1);
  s.number("q_init", &C::q_init, "", "initial value of every table entry", -1e12, 1e12);
  s.include(epsilon_schema(), &C::epsilon);
  // 002 sec. 4's per-episode decay rather than DQN's linear schedule.
  s.default_for("exploration_schedule", "exponential_per_episode");
  s.default_for("exploration_final_eps", "0.01");
  return s;
}

TabularConfig read_tabular(const Schema<TabularConfig>& schema, const OptionValues& values,
                           const LearnerContext& ctx) {
  const std::string learner = schema.owner();
  if (ctx.n_actions < 1)
    throw ConfigError("learner.type", learner + " needs a discrete action set (env.actions)");
  if (ctx.n_envs < 1 || ctx.obs_dim < 1)
    throw std::invalid_argument(learner + ": obs_dim and n_envs must be >= 1");
  TabularConfig c = schema.read(values, "learner");
  c.low_values = parse_number_list(c.low, "learner.low");
  c.high_values = parse_number_list(c.high, "learner.high");
  const auto n = static_cast<std::size_t>(ctx.obs_dim);
  const auto want = [&](const std::string& key, std::size_t got) {
    if (got != n)
      throw ConfigError("learner." + key,
                        fmt::format("{} has {} entries for an observation of {}; give one per "
                                    "observation entry",
                                    key, got, n));
  };
  want("bins", c.bins.size());
  want("low", c.low_values.size());
  want("high", c.high_values.size());
  for (std::size_t i = 0; i < n; ++i)
    if (!(c.low_values[i] < c.high_values[i]))
      throw ConfigError("learner.high", fmt::format("entry {}: high {} must exceed low {}", i,
                                                    c.high_values[i], c.low_values[i]));
  finish_epsilon(c.epsilon, ctx);
  return c;
}

double step_size(const TabularConfig& cfg, std::int64_t episodes) {
  return std::max(
      cfg.learning_rate_final,
      cfg.learning_rate * std::pow(cfg.learning_rate_decay, static_cast<double>(episodes)));
}

TabularLearner::TabularLearner(const TabularConfig& cfg, const LearnerContext& ctx)
    : cfg_(cfg),
      disc_(cfg.bins, cfg.low_values, cfg.high_values),
      q_(QTable::Constant(disc_.n_cells(), ctx.n_actions, cfg.q_init)) {
  pending_.reserve(static_cast<std::size_t>(4 * ctx.n_envs));
}

void TabularLearner::act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) {
  actions.resize(1, obs.cols());
  for (Eigen::Index j = 0; j < obs.cols(); ++j)
    actions(0, j) = static_cast<float>(greedy(q_, disc_.row(obs.col(j).data())));
}

void TabularLearner::observe(const TransitionBatch& b) {
  record(b, disc_, pending_);
  num_timesteps_ += b.obs->cols();
}

void TabularLearner::visit_state(StateVisitor& v) {
  visit_table(v, "q_table", q_);
  visit_transitions(v, "pending", pending_);
  v.value("counters.num_timesteps", num_timesteps_);
  v.value("counters.episodes", episodes_);
}

double TabularLearner::td_step(const Transition& t, double target, double alpha) {
  const double td = target - q_(t.row, t.action);
  q_(t.row, t.action) += alpha * td;
  return std::abs(td);
}

void TabularLearner::finish_update(double abs_td, double alpha, LearnerMetrics& metrics) {
  metrics.set("abs_td_error", abs_td / static_cast<double>(pending_.size()));
  metrics.set("epsilon", epsilon());
  metrics.set("learning_rate", alpha);
  pending_.clear();
}

}  // namespace rlx::tabular
