// Tabular Q-learning, reading top to bottom like Sutton & Barto's box "Q-learning
// (off-policy TD control)" (2018, sec. 6.5):
//   choose a from s epsilon-greedily; take it, observe r, s'
//   Q(s, a) <- Q(s, a) + alpha [r + gamma max_a' Q(s', a') - Q(s, a)]      (eq. 6.8)
// Observations are mapped to table rows by tabular::Discretiser; epsilon and alpha follow
// per-episode schedules (tabular.hpp).
#include "learners/q_learning.hpp"

#include <cmath>

#include "learners/specs.hpp"

namespace rlx {

double q_learning_target(const tabular::QTable& q, long next_row, double reward, double gamma,
                         bool terminated) {
  if (terminated) return reward;
  return reward + gamma * q.row(next_row).maxCoeff();
}

namespace {

using tabular::TabularConfig;

class QLearning final : public Learner {
 public:
  QLearning(const TabularConfig& cfg, const LearnerContext& ctx)
      : cfg_(cfg),
        disc_(cfg.bins, cfg.low_values, cfg.high_values),
        q_(tabular::QTable::Constant(disc_.n_cells(), ctx.n_actions, cfg.q_init)) {
    pending_.reserve(static_cast<std::size_t>(4 * ctx.n_envs));
  }

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    actions.resize(1, obs.cols());
    const double eps = cfg_.epsilon.value(num_timesteps_, episodes_);
    for (Eigen::Index j = 0; j < obs.cols(); ++j)
      actions(0, j) =
          static_cast<float>(tabular::epsilon_greedy(q_, disc_.row(obs.col(j).data()), eps, rng));
  }

  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    actions.resize(1, obs.cols());
    for (Eigen::Index j = 0; j < obs.cols(); ++j)
      actions(0, j) = static_cast<float>(tabular::greedy(q_, disc_.row(obs.col(j).data())));
  }

  void observe(const TransitionBatch& b) override {
    tabular::record(b, disc_, pending_);
    num_timesteps_ += b.obs->cols();
  }

  bool update(Rng&, LearnerMetrics& metrics) override {
    if (pending_.empty()) return false;
    double abs_td = 0.0;
    const double alpha = tabular::step_size(cfg_, episodes_);
    for (const tabular::Transition& t : pending_) {
      // eq. (6.8): bootstrap from the greedy value of s' unless s' is terminal.
      const double target = q_learning_target(q_, t.next_row, t.reward, cfg_.gamma, t.terminated);
      const double td = target - q_(t.row, t.action);
      q_(t.row, t.action) += alpha * td;
      abs_td += std::abs(td);
      if (t.terminated || t.truncated) ++episodes_;
    }
    metrics.set("abs_td_error", abs_td / static_cast<double>(pending_.size()));
    metrics.set("epsilon", cfg_.epsilon.value(num_timesteps_, episodes_));
    metrics.set("learning_rate", alpha);
    pending_.clear();
    return true;
  }

  void visit_state(StateVisitor& v) override {
    tabular::visit_table(v, "q_table", q_);
    tabular::visit_transitions(v, "pending", pending_);
    v.value("counters.num_timesteps", num_timesteps_);
    v.value("counters.episodes", episodes_);
  }

  std::string name() const override { return "q_learning"; }

 private:
  TabularConfig cfg_;
  tabular::Discretiser disc_;
  tabular::QTable q_;
  std::vector<tabular::Transition> pending_;
  std::int64_t num_timesteps_ = 0;  // env steps observed, all envs together
  std::int64_t episodes_ = 0;       // finished training episodes
};

std::unique_ptr<Learner> make_q_learning(const LearnerConfig& cfg, const LearnerContext& ctx,
                                         Rng&) {
  return std::make_unique<QLearning>(tabular::read_tabular(q_learning_schema(), cfg.values, ctx),
                                     ctx);
}

}  // namespace

const Schema<tabular::TabularConfig>& q_learning_schema() {
  static const Schema<tabular::TabularConfig> s = tabular::tabular_schema("learner q_learning");
  return s;
}

LearnerSpec q_learning_spec() {
  LearnerSpec s;
  s.name = "q_learning";
  s.summary =
      "tabular Q-learning over a uniform grid of the observation, epsilon-greedy, discrete "
      "actions";
  s.source = "Watkins 1989; Sutton & Barto 2018 sec. 6.5 eq. (6.8)";
  s.continuous_actions = false;
  s.on_policy = false;
  s.params = q_learning_schema().describe();
  s.make = &make_q_learning;
  return s;
}

}  // namespace rlx
