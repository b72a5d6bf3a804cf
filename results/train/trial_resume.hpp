#pragma once
// --resume of one trial: what its directory holds decides whether the trial is done, goes on
// from its checkpoint, or is extended (train.steps raised past its end); a checkpoint or a
// config.yaml of another scenario is refused, naming the first key that differs.
#include <string>

#include "results/train/train_run.hpp"

namespace rlx {

// What --resume finds in a trial directory: nothing to do (a completion marker: the trial
// ended, `out` says how), or a trainer to continue (possibly already at its budget, when a
// kill came between the final checkpoint and the marker: the commit is then written again).
bool resume_trial(const Scenario& s, const std::string& scenario_yaml, const std::string& ckpt_path,
                  const TrainOptions& opt, Learner& learner, Trainer& trainer, TrialOutcome& out,
                  LearnerMetrics& last);

}  // namespace rlx
