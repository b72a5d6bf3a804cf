#pragma once
// The on-policy rollout of PPO and A2C (SB3 RolloutBuffer) as a value type, and GAE as a free
// function.
//
// Layout: step t of env e is column / entry t * n_envs + e. `episode_end[t*E+e]` is 1 when
// the episode of env e ended at step t, by termination OR truncation: SB3 folds the
// truncation bootstrap into the reward (r += gamma V(final_obs), on_policy_algorithm.py), so
// GAE then treats both ends alike and never bootstraps across an episode boundary.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "core/learn/state_visitor.hpp"

namespace rlx {

struct RolloutBuffer {
  int n_steps = 0, n_envs = 0, obs_dim = 0, act_dim = 0;
  int pos = 0;  // lockstep steps stored so far, in [0, n_steps]

  Eigen::MatrixXf obs;      // obs_dim x (n_steps n_envs), as the policy saw them (normalised)
  Eigen::MatrixXf actions;  // act_dim x (n_steps n_envs): the UNCLIPPED Gaussian samples
  Eigen::VectorXf rewards, values, log_probs, advantages, returns;
  std::vector<std::uint8_t> episode_end;

  RolloutBuffer() = default;
  RolloutBuffer(int n_steps, int n_envs, int obs_dim, int act_dim);

  int size() const { return n_steps * n_envs; }
  bool full() const { return pos == n_steps; }
  void reset() { pos = 0; }

  // `<prefix>.pos`, `.obs` [n, obs_dim], `.actions`, `.rewards`, ... (n = n_steps n_envs);
  // loading checks pos against n_steps.
  void visit_state(StateVisitor& v, const std::string& prefix);
};

// Generalised advantage estimation (Schulman et al. 2016, eq. 16), as SB3
// RolloutBuffer.compute_returns_and_advantage:
//   delta_t = r_t + gamma V(s_{t+1}) (1 - end_t) - V(s_t)
//   A_t     = delta_t + gamma lambda (1 - end_t) A_{t+1}
//   R_t     = A_t + V(s_t)   (the value target: TD(lambda) return)
// with V(s_T) = last_values (n_envs) after the final step. Writes buf.advantages, buf.returns.
void compute_gae(RolloutBuffer& buf, const Eigen::Ref<const Eigen::VectorXf>& last_values,
                 float gamma, float gae_lambda);

}  // namespace rlx
