#pragma once
// Which scenario keys a bare name may mean, for a user who wrote `rlx train X --steps 1000`:
// the dotted keys (train.steps) whose last part is that name.
#include <string>
#include <vector>

namespace rlx {

// The keys of train:, env: and plant: (dt, integrator) and every registered learner's
// hyperparameters (learner.<name>) whose last part is `leaf`; empty when none is.
std::vector<std::string> scenario_keys_ending_in(const std::string& leaf);

}  // namespace rlx
