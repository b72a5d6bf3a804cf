#pragma once
// The `train:` section: budget, seeds and the evaluation schedule of `rlx train`.
#include <cstdint>
#include <string>
#include <vector>

namespace rlx {

struct EvalConfig {
  long every = 5000;  // env steps between greedy evaluations (0 = only at the end)
  int episodes = 10;  // episodes per evaluation

  bool operator==(const EvalConfig&) const = default;
};

// `train.stop_when`: training ends at the first greedy evaluation whose `metric` reaches
// `at_least` (001 Fig. 3.4: "train until the reward passes 350, then abort"; SB3's
// StopTrainingOnRewardThreshold stops at best_mean_reward >= reward_threshold, the same test).
// The step of that evaluation is the trial's steps_to_threshold, so its resolution is
// train.eval.every.
struct StopRule {
  // "" = no rule; "mean_return" or "success_rate" of the greedy evaluation, or
  // "train_mean_return": the mean return of the last `window` training episodes (SB3's
  // rollout/ep_rew_mean, exploration noise included), tested at the same evaluation points.
  std::string metric;
  double at_least = 0.0;
  int window = 100;  // train_mean_return: episodes averaged (SB3's ep_info_buffer holds 100)

  bool active() const { return !metric.empty(); }
  bool operator==(const StopRule&) const = default;
};

struct TrainConfig {
  long steps = 100000;  // env steps per trial (all envs together)
  // Training episodes per trial (0 = no limit): with it, `steps` is only a cap. Papers that
  // count episodes (003: 250 episodes of at most 750 steps) budget this way.
  long episodes = 0;
  std::vector<std::uint64_t> seeds = {0};  // one trial per seed
  int n_envs = 1;                          // envs stepped in lockstep (on-policy learners)
  EvalConfig eval;
  long checkpoint_every = 0;  // env steps between checkpoints (0 = at the end only)
  StopRule stop_when;
  // Keep the best agent (002 keeps the agent of its best evaluation): after each train.eval
  // whose mean return beats every earlier one, checkpoint_best.safetensors is rewritten.
  bool keep_best = false;
  // updates.csv holds every updates_every-th update of the learner (the first always);
  // 0 = the learner's default (`rlx list learners NAME`: 1, or 100 for per-step learners).
  int updates_every = 0;

  bool operator==(const TrainConfig&) const = default;
};

}  // namespace rlx
