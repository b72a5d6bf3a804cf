#include "learners/tabular.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/config_error.hpp"
#include "core/random/distribution.hpp"

namespace rlx::tabular {

EpsilonKind epsilon_kind_from_name(const std::string& name, const std::string& key) {
  if (name == "linear") return EpsilonKind::kLinear;
  if (name == "exponential_per_episode") return EpsilonKind::kExponentialPerEpisode;
  throw ConfigError(key, "'" + name +
                             "' is not an exploration schedule; expected linear, "
                             "exponential_per_episode");
}

double EpsilonSchedule::value(std::int64_t num_timesteps, std::int64_t episodes) const {
  if (kind == EpsilonKind::kExponentialPerEpisode)
    return std::max(final_eps, initial * std::pow(decay, static_cast<double>(episodes)));
  // SB3: progress_remaining = 1 - num_timesteps / total_timesteps, and get_linear_fn(start,
  // end, end_fraction) evaluated at 1 - progress_remaining.
  const double progress = static_cast<double>(num_timesteps) / static_cast<double>(total_steps);
  if (progress > fraction) return final_eps;
  return initial + progress * (final_eps - initial) / fraction;
}

std::vector<HyperParam> epsilon_params(const std::string& schedule, const std::string& initial,
                                       const std::string& final_eps, const std::string& fraction,
                                       const std::string& decay) {
  using K = HyperParam::Kind;
  return {
      {"exploration_schedule", K::text, schedule,
       "epsilon schedule: linear (SB3, over exploration_fraction of the budget) or "
       "exponential_per_episode (eps = max(final, initial * decay^episodes))"},
      {"exploration_initial_eps", K::number, initial, "epsilon at the start", 0, 1},
      {"exploration_final_eps", K::number, final_eps,
       "epsilon at the end of the linear schedule / floor of the exponential one", 0, 1},
      {"exploration_fraction", K::number, fraction,
       "linear: share of the training budget over which epsilon falls", 1e-12, 1},
      {"exploration_decay", K::number, decay,
       "exponential_per_episode: factor applied per finished training episode", 0, 1},
  };
}

EpsilonSchedule read_epsilon(const HyperParams& hp, const LearnerContext& ctx) {
  EpsilonSchedule e;
  e.kind = epsilon_kind_from_name(hp.text("exploration_schedule"), "learner.exploration_schedule");
  e.initial = hp.number("exploration_initial_eps");
  e.final_eps = hp.number("exploration_final_eps");
  e.fraction = hp.number("exploration_fraction");
  e.decay = hp.number("exploration_decay");
  e.total_steps = ctx.total_steps;
  if (e.kind == EpsilonKind::kLinear && ctx.total_steps <= 0)
    throw ConfigError("learner.exploration_schedule",
                      "the linear schedule needs the training budget (train.steps > 0)");
  return e;
}

std::vector<double> number_list(const HyperParams& hp, const std::string& name) {
  std::string v = hp.text(name);
  if (v.size() < 2 || v.front() != '[' || v.back() != ']')
    throw ConfigError("learner." + name, "'" + v + "' is not a list; expected e.g. [-2.4, 2.4]");
  v = v.substr(1, v.size() - 2);
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= v.size()) {
    const auto comma = v.find(',', start);
    const std::string item =
        v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.find_first_not_of(" \t") != std::string::npos) {
      try {
        out.push_back(parse_constant(item));
      } catch (const std::invalid_argument& e) {
        throw ConfigError("learner." + name,
                          "'" + item + "' in " + hp.text(name) + " is not a number: " + e.what());
      }
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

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
    if (n_cells_ > 100'000'000) throw std::invalid_argument("discretiser: more than 1e8 cells");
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

void save_table(TensorStore& store, const std::string& name, const QTable& q) {
  store.put_f64(name, q.data(), {q.rows(), q.cols()});
}

void load_table(const TensorStore& store, const std::string& name, QTable& q) {
  const Tensor& t = store.at(name);
  if (t.shape != std::vector<std::int64_t>{q.rows(), q.cols()})
    throw std::runtime_error(fmt::format("checkpoint tensor '{}' has shape [{}], expected [{}, {}]",
                                         name, fmt::join(t.shape, ", "), q.rows(), q.cols()));
  store.get_f64(name, q.data(), static_cast<std::size_t>(q.size()));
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

void save_transitions(TensorStore& store, const std::string& name,
                      const std::vector<Transition>& t) {
  std::vector<double> flat;
  for (const Transition& x : t)
    flat.insert(flat.end(), {static_cast<double>(x.row), static_cast<double>(x.next_row),
                             static_cast<double>(x.action), static_cast<double>(x.env), x.reward,
                             x.terminated ? 1.0 : 0.0, x.truncated ? 1.0 : 0.0});
  const double none = 0.0;  // a valid pointer for an empty list
  store.put_f64(name, flat.empty() ? &none : flat.data(), {static_cast<std::int64_t>(t.size()), 7});
}

void load_transitions(const TensorStore& store, const std::string& name,
                      std::vector<Transition>& t) {
  const Tensor& ten = store.at(name);
  if (ten.shape.size() != 2 || ten.shape[1] != 7)
    throw std::runtime_error("checkpoint tensor '" + name + "' must have shape [k, 7]");
  std::vector<double> flat(static_cast<std::size_t>(ten.shape[0] * 7));
  store.get_f64(name, flat.data(), flat.size());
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
}

std::vector<HyperParam> tabular_params() {
  using K = HyperParam::Kind;
  std::vector<HyperParam> p = {
      {"bins", K::int_list, "[]",
       "cells per observation dimension (one entry per observation; 1 = ignore it)", 1, 1e6},
      {"low", K::text, "[]",
       "lower edge of the discretised range per observation dimension, e.g. [-2.4, -3, "
       "-0.21, -3.5] (constant expressions allowed); values below fall in the first cell"},
      {"high", K::text, "[]",
       "upper edge per observation dimension; values above fall in the last cell"},
      {"learning_rate", K::number, "0.1", "step size alpha of the TD update", 0, 1},
      {"learning_rate_final", K::number, "0", "floor of the decaying step size", 0, 1},
      {"learning_rate_decay", K::number, "1",
       "step size factor per finished episode: alpha = max(final, alpha0 decay^episodes)", 0, 1},
      {"gamma", K::number, "0.99", "discount factor", 0, 1},
      {"q_init", K::number, "0", "initial value of every table entry", -1e12, 1e12},
  };
  for (auto& e : epsilon_params("exponential_per_episode", "1", "0.01", "0.1", "0.97"))
    p.push_back(e);
  return p;
}

TabularConfig read_tabular(const std::string& learner, const HyperParams& hp,
                           const LearnerContext& ctx) {
  if (ctx.n_actions < 1)
    throw ConfigError("learner.type", learner + " needs a discrete action set (env.actions)");
  if (ctx.n_envs < 1 || ctx.obs_dim < 1)
    throw std::invalid_argument(learner + ": obs_dim and n_envs must be >= 1");
  TabularConfig c;
  c.bins = hp.int_list("bins");
  c.low = number_list(hp, "low");
  c.high = number_list(hp, "high");
  const auto n = static_cast<std::size_t>(ctx.obs_dim);
  const auto want = [&](const std::string& key, std::size_t got) {
    if (got != n)
      throw ConfigError("learner." + key,
                        fmt::format("{} has {} entries for an observation of {}; give one per "
                                    "observation entry",
                                    key, got, n));
  };
  want("bins", c.bins.size());
  want("low", c.low.size());
  want("high", c.high.size());
  for (std::size_t i = 0; i < n; ++i)
    if (!(c.low[i] < c.high[i]))
      throw ConfigError("learner.high", fmt::format("entry {}: high {} must exceed low {}", i,
                                                    c.high[i], c.low[i]));
  c.learning_rate = hp.number("learning_rate");
  c.learning_rate_final = hp.number("learning_rate_final");
  c.learning_rate_decay = hp.number("learning_rate_decay");
  c.gamma = hp.number("gamma");
  c.q_init = hp.number("q_init");
  c.epsilon = read_epsilon(hp, ctx);
  return c;
}

double step_size(const TabularConfig& cfg, std::int64_t episodes) {
  return std::max(
      cfg.learning_rate_final,
      cfg.learning_rate * std::pow(cfg.learning_rate_decay, static_cast<double>(episodes)));
}

}  // namespace rlx::tabular
