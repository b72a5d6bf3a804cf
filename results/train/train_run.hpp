#pragma once
// `rlx train`: one trial per seed of `train.seeds`, each in DIR/seed<k>/ with
//   episodes.csv  episode, steps, return, length, success       (deterministic)
//   evals.csv     steps, mean_return, std_return, success_rate, mean_length (deterministic)
//   timing.csv    episode, steps, wall_s                        (wall clock: not deterministic)
//   updates.csv   steps, update, the learner's own quantities per recorded update
//                 (train.updates_every; deterministic)
//   summary.json  final and best evaluation, steps/s, status
//   config.yaml   the fully resolved scenario
//   checkpoint.safetensors  weights, optimiser and loop state, scenario in the metadata
//   complete.json the completion marker, written last (results/train/trial_marker.hpp): only a
//                 trial that has one is finished for --resume
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "core/learn/trainer.hpp"
#include "scenarios/scenario.hpp"

namespace rlx {

struct TrainOptions {
  std::string out_dir = "runs";
  bool resume = false;          // continue from DIR/seed<k>/checkpoint.safetensors
  std::ostream* log = nullptr;  // progress and log lines (stderr), or none
  bool tty = false;             // overwrite one progress line instead of printing lines
  // Polled between chunks of training (set by the CLI's SIGINT handler): when it turns
  // true the trial writes a checkpoint and its files and stops with status "interrupted".
  const volatile int* stop_requested = nullptr;
  // Stops the same way once the trial has reached this many env steps (0 = never): a
  // deterministic interruption, for tests of --resume.
  long stop_after_step = 0;
  // This seed's place among the seeds of one `rlx train` (1-based), so the progress line's
  // ETA covers them all.
  int trial_number = 1, trial_count = 1;
  // Called after every chunk of training with the fraction of the budget done (sweeps show
  // their running trials' progress with it); may be empty.
  std::function<void(double)> on_progress;
  // Threads that step the trial's n_envs envs (`--env-threads`): changes no result.
  int env_threads = 1;
  // `--tensorboard DIR`: the update series, evaluations and training returns also go to
  // TensorBoard event files in DIR/seed<k>/ ("" = none).
  std::string tensorboard_dir;
};

struct TrialOutcome {
  std::uint64_t seed = 0;
  std::string dir;
  std::string status = "ok";  // "ok" or "failed: <reason>"
  long steps = 0;
  double wall_s = 0.0;
  EvalRecord final_eval;
  bool skipped = false;  // --resume found it finished
};

// With opt.resume: a trial with a completion marker is skipped (or extended, when
// train.steps was raised past its end); one without continues from its checkpoint; stale
// temporaries of a killed writer are removed first. Throws IoError when its outputs cannot
// be written (disk full): that is no result of the trial, and --resume retries it.
TrialOutcome train_trial(const Scenario& s, std::uint64_t seed, const TrainOptions& opt);

// DIR/seed<k>.
std::string trial_dir(const std::string& out_dir, std::uint64_t seed);

// Before `rlx train` writes anything: --out must be a directory (or not exist yet), and a
// trial directory that already holds files is refused unless `resume` (continue it) or
// `force` (delete it first). Throws ScenarioError or IoError.
void prepare_train_out(const std::string& out_dir, const std::vector<std::uint64_t>& seeds,
                       bool resume, bool force);

// Builds the learner a scenario describes for an env (throws ScenarioError on a bad
// hyperparameter, with the file:line:col of the key).
std::unique_ptr<Learner> make_learner(const Scenario& s, const Env& env, int n_envs, Rng& rng);

}  // namespace rlx
