#pragma once
// Tabular Q-learning (Watkins 1989; Sutton & Barto 2018 eq. 6.8) over a uniform
// discretisation of the observation (learners/tabular.hpp) and a discrete action set:
//   Q(s, a) <- Q(s, a) + alpha [r + gamma (1 - terminated) max_a' Q(s', a') - Q(s, a)]
// with epsilon-greedy behaviour. A time-limit truncation bootstraps from s' like any
// non-terminal step.
#include "learners/tabular.hpp"

namespace rlx {

// The options of `learner: {type: q_learning}`.
const Schema<tabular::TabularConfig>& q_learning_schema();

// The off-policy TD target r + gamma (1 - terminated) max_a' Q(s', a').
double q_learning_target(const tabular::QTable& q, long next_row, double reward, double gamma,
                         bool terminated);

}  // namespace rlx
