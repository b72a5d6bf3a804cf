#pragma once
// The training loop of one trial (docs/architecture.md, principle 6: the runner owns the loop). It
// steps n_envs envs in lockstep, hands each transition to the learner, lets it update, runs the
// periodic greedy evaluations and records episodes. The caller drives it in chunks (for a
// progress line and checkpoints) with run_for(); no callbacks.
//
// Random streams, all derived from the trial seed so that results depend only on it:
// stream 0 the learner, 100 + i env i, 1'000'000 + k the k-th evaluation.
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/control/metric_recorder.hpp"
#include "core/env/env.hpp"
#include "core/learn/learner.hpp"
#include "core/learn/train_config.hpp"
#include "core/learn/update_log.hpp"
#include "core/learn/worker_pool.hpp"

namespace rlx {

struct EpisodeRecord {
  long episode = 0;  // 1-based, over all envs
  long steps = 0;    // env steps of the trial when it ended
  double ret = 0.0;
  long length = 0;
  double wall_s = 0.0;   // wall-clock seconds since the trial started (not deterministic)
  bool success = false;  // success_if held when the episode ended (false without one)
};

struct EvalRecord {
  long steps = 0;
  double mean_return = 0.0;
  double std_return = 0.0;
  double success_rate = -1.0;  // -1 when the env defines no success_if
  double mean_length = 0.0;
};

// One greedy episode, as evaluations report it.
struct GreedyEpisode {
  double ret = 0.0;
  long length = 0;
  bool success = false;      // success_if at the last step
  double final_error = 0.0;  // env.error at the last step (0 without one)
  // The first step at which success_if held, or env.max_steps when it never did (so a
  // mean over episodes is "steps to reach the goal" with failures counted as the budget).
  long steps_to_goal = 0;
  bool reached_goal = false;  // success_if held at some step
  ControlMetrics control;     // filled when run with a MetricRecorder
};

// `episodes` greedy episodes of a learner on `env`, initial states from `rng`; with a
// `recorder` (built on the same env), each episode's control metrics too. Throws
// std::runtime_error when the learner produces a non-finite action.
std::vector<GreedyEpisode> run_greedy_episodes(Env& env, Learner& learner, int episodes, Rng& rng,
                                               MetricRecorder* recorder = nullptr);

// Greedy evaluation of a learner on `env`, `episodes` episodes from `rng`.
EvalRecord evaluate_greedy(Env& env, Learner& learner, int episodes, Rng& rng);

// Where the wall time of a trial went (seconds, this session only).
struct TrainerTimings {
  double act_s = 0.0;     // learner.act (policy inference and exploration noise)
  double env_s = 0.0;     // env steps and resets
  double update_s = 0.0;  // learner.observe + learner.update
  // Action components the env clipped to the input bounds (outside [-1, 1] with
  // env.normalize_actions, else outside [lo, hi]): a sign of a policy pushing the limits.
  long clipped_actions = 0;
  double eval_s = 0.0;  // greedy evaluations
};

class Trainer {
 public:
  Trainer(std::vector<std::unique_ptr<Env>> envs, std::unique_ptr<Env> eval_env, Learner& learner,
          const TrainConfig& cfg, std::uint64_t seed);

  // Runs until `max_steps` more env steps have been taken, the budget is spent, or a
  // checkpoint point (train.checkpoint_every) is reached, or (train.keep_best) an evaluation
  // sets a new best, or `max_wall_s` seconds have passed (checked after each lockstep step,
  // so at least one is taken), whichever comes first. Where it stops changes no result: the
  // caller uses the time bound to look at Ctrl-C and its progress line often enough when a
  // step is slow. Throws IntegrationError (solver failure) or std::runtime_error (non-finite
  // learner output).
  void run_for(long max_steps, double max_wall_s = std::numeric_limits<double>::infinity());

  // Steps the envs of one lockstep step on up to `threads` threads (`--env-threads`; at most
  // one per env, 1 = serial). Each env owns its state, RNG stream and buffers, so every
  // result is the same bits whatever the thread count.
  void set_env_threads(int threads);

  // Records every `every`-th update in update_log() (the first always; 1 = every update).
  // The learner's spec gives the default when train.updates_every is 0.
  void set_updates_every(int every);

  bool finished() const {
    return step_ >= cfg_.steps || threshold_reached() ||
           (cfg_.episodes > 0 && static_cast<long>(episodes_.size()) >= cfg_.episodes);
  }
  // train.stop_when: whether an evaluation met it, at which step, and the wall-clock seconds
  // of the trial at that moment (NaN until it is met; not deterministic).
  bool threshold_reached() const { return threshold_step_ >= 0; }
  long steps_to_threshold() const { return threshold_step_; }
  double time_to_threshold() const { return threshold_wall_s_; }
  bool at_checkpoint() const;  // the last run_for() stopped at a checkpoint point
  // train.keep_best: the last run_for() stopped right after an evaluation whose mean return
  // beat every earlier one, so the caller can save this agent (checkpoint_best.safetensors).
  bool at_new_best() const { return at_new_best_; }
  long step() const { return step_; }
  const std::vector<EpisodeRecord>& episodes() const { return episodes_; }
  const std::vector<EvalRecord>& evals() const { return evals_; }
  const LearnerMetrics& last_metrics() const { return last_metrics_; }
  // Updates the learner has made in this trial (all sessions), and the recorded ones.
  long updates_done() const { return updates_done_; }
  const UpdateLog& update_log() const { return update_log_; }
  double wall_seconds() const;
  const TrainerTimings& timings() const { return timings_; }

  // The loop's own state (RNGs, envs mid-episode, counters, records); the learner saves
  // its own. load() replaces a freshly constructed trainer's state. Wall-clock times are
  // not part of it (a checkpoint must be byte-identical between identical runs); the
  // caller keeps them beside the checkpoint and hands them back with restore_wall().
  void save(TensorStore& out) const;
  void load(const TensorStore& in);
  void restore_wall(const std::vector<double>& episode_wall_s, double elapsed_s);

 private:
  static long count_clipped(const Env& env, const double* action);
  void step_env(int i);
  void evaluate_now();
  bool meets_stop_rule(const EvalRecord& e) const;
  long next_boundary() const;

  std::vector<std::unique_ptr<Env>> envs_;
  std::unique_ptr<Env> eval_env_;
  Learner& learner_;
  TrainConfig cfg_;
  std::uint64_t seed_;
  Rng learner_rng_;
  std::vector<Rng> env_rngs_;

  Eigen::MatrixXf obs_, next_obs_, actions_;
  Eigen::VectorXf rewards_;
  std::vector<std::uint8_t> terminated_, truncated_;
  // Per-env buffers of step_env and the resets: observation, action in double, clipped
  // components
  std::vector<std::vector<double>> env_obs_, env_act_;
  std::vector<long> clipped_;
  std::unique_ptr<WorkerPool> pool_;  // null: serial
  std::vector<double> ep_return_;
  std::vector<long> ep_length_;

  long step_ = 0;
  long evals_done_ = 0;
  std::vector<EpisodeRecord> episodes_;
  std::vector<EvalRecord> evals_;
  LearnerMetrics last_metrics_;
  long updates_done_ = 0;
  int updates_every_ = 1;
  UpdateLog update_log_;
  TrainerTimings timings_;
  long threshold_step_ = -1;  // the step of the evaluation that met train.stop_when
  bool at_new_best_ = false;
  double threshold_wall_s_ = std::numeric_limits<double>::quiet_NaN();
  double wall_offset_ = 0.0;  // wall seconds of earlier sessions (resume)
  double start_time_ = 0.0;
};

}  // namespace rlx
