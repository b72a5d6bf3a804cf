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

class QLearning final : public tabular::TabularLearner {
 public:
  QLearning(const TabularConfig& cfg, const LearnerContext& ctx) : TabularLearner(cfg, ctx) {}

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    actions.resize(1, obs.cols());
    const double eps = epsilon();
    for (Eigen::Index j = 0; j < obs.cols(); ++j)
      actions(0, j) =
          static_cast<float>(tabular::epsilon_greedy(q_, disc_.row(obs.col(j).data()), eps, rng));
  }

  bool update(Rng&, LearnerMetrics& metrics) override {
    if (pending_.empty()) return false;
    double abs_td = 0.0;
    const double alpha = tabular::step_size(cfg_, episodes_);
    for (const tabular::Transition& t : pending_) {
      // eq. (6.8): bootstrap from the greedy value of s' unless s' is terminal.
      const double target = q_learning_target(q_, t.next_row, t.reward, cfg_.gamma, t.terminated);
      abs_td += td_step(t, target, alpha);
      if (t.terminated || t.truncated) ++episodes_;
    }
    finish_update(abs_td, alpha, metrics);
    return true;
  }

  std::string name() const override { return "q_learning"; }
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
  s.updates_every = 100;  // an update at (nearly) every env step
  s.params = q_learning_schema().describe();
  s.make = &make_q_learning;
  return s;
}

}  // namespace rlx
