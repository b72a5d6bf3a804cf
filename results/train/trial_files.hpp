#pragma once
// The files of a trial directory that one commit writes (results/train/train_run.hpp lists
// them), each atomically, in this order: the checkpoint (unless `with_checkpoint` is false: a
// failed trial keeps its last good one, which is no state to continue from), summary.json,
// then the CSVs. A kill between two of them leaves files that disagree; they are never read
// as a result, because a trial is finished only once its completion marker, written after the
// last commit, is on disk (results/train/trial_marker.hpp), and --resume rewrites them all
// from the checkpoint otherwise.
#include <cstdint>
#include <string>
#include <vector>

#include "core/learn/trainer.hpp"
#include "scenarios/scenario.hpp"

namespace rlx {

// One commit of the trial's state now; `status` and `last` (the learner's last update) go
// into summary.json.
void write_trial_files(const Scenario& s, const std::string& dir, const Trainer& trainer,
                       const Learner& learner, std::uint64_t seed, const std::string& status,
                       const std::string& scenario_yaml, const LearnerMetrics& last,
                       bool with_checkpoint = true);

// train.keep_best: the agent of the evaluation that just beat every earlier one, as a
// checkpoint `rlx eval` and `rlx simulate` read (its step and mean return in the metadata).
// Written before training goes on, so a kill can lose it only together with that evaluation,
// which --resume then repeats.
void write_best_checkpoint(const Scenario& s, const std::string& dir, const Trainer& trainer,
                           const Learner& learner, std::uint64_t seed,
                           const std::string& scenario_yaml);

// Reads timing.csv back (resume): wall seconds per episode (none when the file is missing).
std::vector<double> read_timing(const std::string& path);

}  // namespace rlx
