#pragma once
// The `train:` section: budget, seeds and the evaluation schedule of `rlx train`.
#include <cstdint>
#include <vector>

namespace rlx {

struct EvalConfig {
  long every = 5000;  // env steps between greedy evaluations (0 = only at the end)
  int episodes = 10;  // episodes per evaluation

  bool operator==(const EvalConfig&) const = default;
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

  bool operator==(const TrainConfig&) const = default;
};

}  // namespace rlx
