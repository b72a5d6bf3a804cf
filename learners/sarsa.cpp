// Tabular SARSA, reading top to bottom like Sutton & Barto's box "Sarsa (on-policy TD
// control)" (2018, sec. 6.4):
//   take a, observe r, s'; choose a' from s' epsilon-greedily
//   Q(s, a) <- Q(s, a) + alpha [r + gamma Q(s', a') - Q(s, a)]             (eq. 6.7)
//   s <- s'; a <- a'
// The runner calls act() for s' after update(), so update() draws a' (with the Q before this
// step's update, as the box does) and keeps it per env; act() then returns that planned a'.
// At a terminal s' the target is r; at a time limit a' is drawn for the bootstrap only and the
// next episode starts afresh.
#include "learners/sarsa.hpp"

#include <cmath>

#include "learners/specs.hpp"

namespace rlx {

double sarsa_target(const tabular::QTable& q, long next_row, int next_action, double reward,
                    double gamma, bool terminated) {
  if (terminated) return reward;
  return reward + gamma * q(next_row, next_action);
}

namespace {

using tabular::TabularConfig;

class Sarsa final : public tabular::TabularLearner {
 public:
  Sarsa(const TabularConfig& cfg, const LearnerContext& ctx)
      : TabularLearner(cfg, ctx),
        plan_action_(static_cast<std::size_t>(ctx.n_envs), 0),
        plan_row_(static_cast<std::size_t>(ctx.n_envs), -1) {}

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    actions.resize(1, obs.cols());
    const double eps = epsilon();
    for (Eigen::Index j = 0; j < obs.cols(); ++j) {
      const auto k = static_cast<std::size_t>(j);
      const long row = disc_.row(obs.col(j).data());
      // The a' the last update bootstrapped from, if this is the s' it was drawn in.
      const bool planned = k < plan_row_.size() && plan_row_[k] == row;
      actions(0, j) = static_cast<float>(planned ? plan_action_[k]
                                                 : tabular::epsilon_greedy(q_, row, eps, rng));
      if (k < plan_row_.size()) plan_row_[k] = -1;
    }
  }

  bool update(Rng& rng, LearnerMetrics& metrics) override {
    if (pending_.empty()) return false;
    double abs_td = 0.0;
    const double alpha = tabular::step_size(cfg_, episodes_);
    const double eps = epsilon();  // what act() would use
    for (const tabular::Transition& t : pending_) {
      const auto k = static_cast<std::size_t>(t.env);
      // Choose a' from s' with the behaviour policy (before Q(s, a) changes).
      int next_action = 0;
      if (!t.terminated) next_action = tabular::epsilon_greedy(q_, t.next_row, eps, rng);
      // eq. (6.7)
      const double target =
          sarsa_target(q_, t.next_row, next_action, t.reward, cfg_.gamma, t.terminated);
      abs_td += td_step(t, target, alpha);
      const bool done = t.terminated || t.truncated;
      if (k < plan_row_.size()) {
        plan_row_[k] = done ? -1 : t.next_row;  // a' is taken only if the episode goes on
        plan_action_[k] = next_action;
      }
      if (done) ++episodes_;
    }
    finish_update(abs_td, alpha, metrics);
    return true;
  }

  void visit_state(StateVisitor& v) override {
    TabularLearner::visit_state(v);  // q_table, pending, counters
    // Per env: [row of s', a'] of the planned next action.
    std::vector<std::int64_t> plan;
    for (std::size_t k = 0; k < plan_row_.size(); ++k) {
      plan.push_back(plan_row_[k]);
      plan.push_back(plan_action_[k]);
    }
    v.i64("plan", plan.data(), {static_cast<std::int64_t>(plan_row_.size()), 2});
    if (!v.loading()) return;
    for (std::size_t k = 0; k < plan_row_.size(); ++k) {
      plan_row_[k] = static_cast<long>(plan[2 * k]);
      plan_action_[k] = static_cast<int>(plan[2 * k + 1]);
    }
  }

  std::string name() const override { return "sarsa"; }

 private:
  std::vector<int> plan_action_;  // per env: the a' drawn in s' by the last update
  std::vector<long> plan_row_;    // per env: the row of that s'; -1 = no plan
};

std::unique_ptr<Learner> make_sarsa(const LearnerConfig& cfg, const LearnerContext& ctx, Rng&) {
  return std::make_unique<Sarsa>(tabular::read_tabular(sarsa_schema(), cfg.values, ctx), ctx);
}

}  // namespace

const Schema<tabular::TabularConfig>& sarsa_schema() {
  static const Schema<tabular::TabularConfig> s = tabular::tabular_schema("learner sarsa");
  return s;
}

LearnerSpec sarsa_spec() {
  LearnerSpec s;
  s.name = "sarsa";
  s.summary =
      "tabular SARSA (on-policy TD control) over a uniform grid of the observation, "
      "epsilon-greedy, discrete actions";
  s.source = "Rummery & Niranjan 1994; Sutton & Barto 2018 sec. 6.4 eq. (6.7)";
  s.continuous_actions = false;
  s.on_policy = true;  // any number of lockstep envs: the planned a' is kept per env
  s.updates_every = 100;  // an update at (nearly) every env step
  s.params = sarsa_schema().describe();
  s.make = &make_sarsa;
  return s;
}

}  // namespace rlx
