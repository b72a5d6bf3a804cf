#pragma once
// What the value-based learners for a discrete action set share (DQN, Q-learning, SARSA), as
// free functions and value types: epsilon schedules, the uniform
// discretisation of an observation into a table row, number lists written as text, and
// Q-table helpers.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/config/schema.hpp"
#include "core/learn/learner.hpp"
#include "core/learn/state_visitor.hpp"
#include "core/random/rng.hpp"
#include "learners/registry.hpp"

namespace rlx::tabular {

// ---- Epsilon-greedy exploration schedules ---------------------------------------------------
//   linear (SB3 DQN get_linear_fn): with f = num_timesteps / total_steps,
//       eps = initial + f (final - initial) / fraction  while f <= fraction, else final;
//   exponential_per_episode (002 sec. 4: start 1, decay 0.97 or 0.98, floor 0.01):
//       eps = max(final, initial decay^episodes), episodes = finished training episodes.
enum class EpsilonKind { kLinear, kExponentialPerEpisode };

struct EpsilonSchedule {
  EpsilonKind kind = EpsilonKind::kLinear;
  double initial = 1.0;
  double final_eps = 0.05;
  double fraction = 0.1;  // linear: share of total_steps over which eps falls
  double decay = 0.97;    // exponential: factor per finished episode
  long total_steps = 0;   // linear: the training budget (LearnerContext::total_steps)
  double value(std::int64_t num_timesteps, std::int64_t episodes) const;
};

// exploration_schedule, exploration_initial_eps, exploration_final_eps, exploration_fraction,
// exploration_decay, with EpsilonSchedule's defaults (SB3 DQN's); a learner that includes it
// sets its own with default_for().
Schema<EpsilonSchedule> epsilon_schema();
// Sets total_steps from the context; a linear schedule needs ctx.total_steps > 0
// (ConfigError otherwise).
void finish_epsilon(EpsilonSchedule& e, const LearnerContext& ctx);

// ---- Uniform discretisation of an observation -----------------------------------------------
// Dimension i is cut into bins[i] equal cells over [low[i], high[i]]; values outside fall into
// the first or last cell (the open-ended edge cells of Barto et al. 1983's boxes). A dimension
// with 1 bin is ignored. The row of a cell tuple (c_0, ..., c_{n-1}) is row-major,
// c_0 (bins_1 ... bins_{n-1}) + ... + c_{n-1}.
class Discretiser {
 public:
  Discretiser() = default;
  // Throws std::invalid_argument for mismatched sizes, bins < 1 or low >= high.
  Discretiser(std::vector<int> bins, std::vector<double> low, std::vector<double> high);
  long n_cells() const { return n_cells_; }
  int dims() const { return static_cast<int>(bins_.size()); }
  int cell(int dim, double value) const;  // 0 .. bins[dim]-1
  long row(const float* obs) const;       // obs has dims() entries

 private:
  std::vector<int> bins_;
  std::vector<double> low_, high_;
  long n_cells_ = 1;
};

// ---- Q tables (n_cells x n_actions, double) -------------------------------------------------
using QTable = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// argmax_a Q(row, a); ties go to the lowest index (deterministic, like numpy's argmax).
int greedy(const QTable& q, long row);
// With probability eps a uniform action, else greedy (one uniform01 draw, plus one index draw
// when exploring).
int epsilon_greedy(const QTable& q, long row, double eps, Rng& rng);
// `<name>` as [n_cells, n_actions] f64 (a load checks the shape).
void visit_table(StateVisitor& v, const std::string& name, QTable& q);

// ---- Transitions waiting for update() ------------------------------------------------------
struct Transition {
  long row = 0, next_row = 0;  // table rows of s and s'
  int action = 0;
  int env = 0;
  double reward = 0.0;
  bool terminated = false;  // terminal s': no bootstrap
  bool truncated = false;   // time limit: bootstrap from s'
};
// Appends one Transition per env of the batch (the caller reserves `out`).
void record(const TransitionBatch& b, const Discretiser& d, std::vector<Transition>& out);
// `<name>` as [k, 7] f64 rows (row, next_row, action, env, reward, terminated, truncated).
void visit_transitions(StateVisitor& v, const std::string& name, std::vector<Transition>& t);

// ---- The options Q-learning and SARSA share ------------------------------------------------
struct TabularConfig {
  std::vector<int> bins;
  std::string low = "[]", high = "[]";  // number lists, read by read_tabular()
  double learning_rate = 0.1;
  double learning_rate_final = 0.0;
  double learning_rate_decay = 1.0;  // per finished episode: max(final, lr decay^episodes)
  double gamma = 0.99;
  double q_init = 0.0;
  EpsilonSchedule epsilon;
  // low and high as numbers, resolved by read_tabular().
  std::vector<double> low_values, high_values;
};
// bins, low, high, learning_rate, learning_rate_final, learning_rate_decay, gamma, q_init and
// epsilon_schema() (exponential_per_episode from 1 to 0.01 by default).
Schema<TabularConfig> tabular_schema(const std::string& owner);
// Reads the learner's options and checks them against the context (obs_dim entries, a
// discrete action set).
TabularConfig read_tabular(const Schema<TabularConfig>& schema, const OptionValues& values,
                           const LearnerContext& ctx);
// The step size after `episodes` finished episodes.
double step_size(const TabularConfig& cfg, std::int64_t episodes);

// ---- The learner Q-learning and SARSA share -------------------------------------------------
// A Q table over the discretised observation, the transitions of the last step, and the step
// and episode counters the schedules follow. Acting greedily, recording transitions, the TD
// step, the metrics of an update and the saved state are the same for both; what differs is
// the target (and SARSA's planned a').
class TabularLearner : public Learner {
 public:
  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override;
  void observe(const TransitionBatch& b) override;
  // q_table, pending, counters.num_timesteps, counters.episodes.
  void visit_state(StateVisitor& v) override;

 protected:
  TabularLearner(const TabularConfig& cfg, const LearnerContext& ctx);
  // The exploration rate act() uses now.
  double epsilon() const { return cfg_.epsilon.value(num_timesteps_, episodes_); }
  // Q(s, a) += alpha (target - Q(s, a)) for t's s and a; returns |target - Q(s, a)|.
  double td_step(const Transition& t, double target, double alpha);
  // Sets the metrics of an update over pending_ (mean |TD error|, epsilon, learning rate)
  // and clears pending_.
  void finish_update(double abs_td, double alpha, LearnerMetrics& metrics);

  TabularConfig cfg_;
  Discretiser disc_;
  QTable q_;
  std::vector<Transition> pending_;
  std::int64_t num_timesteps_ = 0;  // env steps observed, all envs together
  std::int64_t episodes_ = 0;       // finished training episodes
};

}  // namespace rlx::tabular
