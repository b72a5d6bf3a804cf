#pragma once
// Tabular SARSA (Rummery & Niranjan 1994; Sutton & Barto 2018 eq. 6.7) over a uniform
// discretisation of the observation (learners/tabular.hpp) and a discrete action set:
//   Q(s, a) <- Q(s, a) + alpha [r + gamma (1 - terminated) Q(s', a') - Q(s, a)],
// a' being the epsilon-greedy action the learner then TAKES in s' (on-policy). A
// truncated episode bootstraps from an a' drawn in its final state and never taken.
#include "learners/tabular.hpp"

namespace rlx {

// The options of `learner: {type: sarsa}`.
const Schema<tabular::TabularConfig>& sarsa_schema();

// The on-policy TD target r + gamma (1 - terminated) Q(s', a').
double sarsa_target(const tabular::QTable& q, long next_row, int next_action, double reward,
                    double gamma, bool terminated);

}  // namespace rlx
