#pragma once
// The policy of a trained checkpoint as a controller of an env of the same shape, for
// `rlx simulate --policy CHECKPOINT`: observations in, plant inputs out (the same mapping
// the env applies in training: [-1, 1] scaled to the input bounds, or a discrete action's
// input vector).
#include <memory>
#include <string>
#include <vector>

#include "core/env/env.hpp"
#include "core/learn/learner.hpp"

namespace rlx {

class CheckpointPolicy {
 public:
  // Throws CheckpointError for an unreadable checkpoint, ScenarioError when the checkpoint
  // was trained on observations or inputs other than `env`'s.
  CheckpointPolicy(const std::string& path, const Env& env);
  ~CheckpointPolicy();

  // The input for observation `obs`: greedy, or sampled from the exploration policy.
  void input(const Env& env, const std::vector<double>& obs, bool stochastic, Rng& rng, double* u);
  const std::string& learner() const { return learner_name_; }

 private:
  std::unique_ptr<Learner> learner_;
  std::string learner_name_;
  Eigen::MatrixXf obs_, action_;
  std::vector<double> action_d_;  // the action in double, as the env takes it
};

}  // namespace rlx
