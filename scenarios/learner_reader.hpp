#pragma once
// Private to scenarios/: the `learner:` and `train:` sections of a scenario.
#include "scenarios/scenario.hpp"
#include "scenarios/yaml_reader.hpp"

namespace rlx::scenario_detail {

// The learner type and its options as written, then every option not written at its default.
void read_learner(Reader& r, const Entry& section, LearnerConfig& lc);
// Budget, seeds, lockstep envs, evaluation and checkpoint schedule; counts are whole numbers.
void read_train(Reader& r, const Entry& section, TrainConfig& tc);

}  // namespace rlx::scenario_detail
