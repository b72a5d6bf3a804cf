#pragma once
// Where `rlx train` writes when no --out is given: a folder named after the scenario, as RL
// Zoo names its logs/<algo>/<env>_<n>, numbered when it is taken, so that a second scenario
// (or a second run of the same one) never collides with the first.
#include <string>

namespace rlx {

// "runs/<name>" for the scenario `name` (characters other than letters, digits, '.', '_' and
// '-' become '_'), or the first of "runs/<name>_2", "_3", ... that is absent or empty. With
// `reuse` (--resume, --force): the last of that sequence that exists, so the run continues
// where it went (the first when none exists).
std::string default_train_out(const std::string& name, bool reuse);

}  // namespace rlx
