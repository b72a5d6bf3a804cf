#pragma once
// A fixed-capacity ring buffer of transitions for the off-policy learners (DDPG, TD3, SAC, DQN,
// dqn_continuous), as a value type. Stores float obs, action, reward, next_obs and `terminated`
// (1 = a true terminal state, no bootstrap). A time-limit truncation is stored as
// terminated = 0 with next_obs = the final observation, so the learner bootstraps from it:
// SB3's ReplayBuffer with handle_timeout_termination=True.
//
// Sampling is uniform with replacement over the filled part (SB3: np.random.randint(0, upper,
// size=batch)), drawn from the caller's Rng into a caller-owned batch whose matrices keep their
// storage between calls, so add() and sample() never allocate after the first sample.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/learn/state_visitor.hpp"
#include "core/random/rng.hpp"

namespace rlx {

// One sampled mini-batch, column-major (features x batch) like the networks want it.
struct ReplaySample {
  Eigen::MatrixXf obs;         // obs_dim x batch
  Eigen::MatrixXf actions;     // act_dim x batch
  Eigen::MatrixXf rewards;     // 1 x batch
  Eigen::MatrixXf next_obs;    // obs_dim x batch
  Eigen::MatrixXf terminated;  // 1 x batch, 1.0 where the next state is terminal
};

class ReplayBuffer {
 public:
  ReplayBuffer() = default;
  // Storage for `capacity` transitions is reserved (not touched) up front, like SB3's
  // preallocated numpy arrays; the OS commits pages only as they are written.
  ReplayBuffer(long capacity, int obs_dim, int act_dim);

  long capacity() const { return capacity_; }
  long size() const { return full_ ? capacity_ : pos_; }
  long pos() const { return pos_; }  // the slot the next add() writes
  bool full() const { return full_; }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }

  // Appends one transition, overwriting the oldest once full. obs/next_obs have obs_dim
  // entries, action act_dim.
  void add(const float* obs, const float* action, float reward, const float* next_obs,
           bool terminated);

  // `batch` transitions uniformly with replacement. Throws std::logic_error when empty.
  void sample(int batch, Rng& rng, ReplaySample& out) const;
  // The transitions at storage slots `indices` (each in [0, size())), for learners that pick
  // their own indices (SB3 splits sample() from _get_samples()). Allocation-free once shaped.
  void gather(const std::vector<long>& indices, ReplaySample& out) const;

  // The filled part and the positions as `<prefix>capacity`, `<prefix>pos`, `<prefix>full`
  // (i64) and `<prefix>obs`, `<prefix>actions`, `<prefix>rewards`, `<prefix>next_obs`,
  // `<prefix>terminated` (f32, row-major transition x feature). Loading checks the capacity
  // and the dimensions and throws std::runtime_error naming the tensor on a mismatch.
  void visit_state(StateVisitor& v, const std::string& prefix);
  // The layout of dqn_continuous's checkpoints (from when it kept its own ring): every slot of
  // the capacity, zeros beyond the filled part, as `<prefix>obs`, `<prefix>next_obs` [capacity,
  // obs_dim], `<prefix>action`, `<prefix>reward` [capacity] (f32; act_dim must be 1),
  // `<prefix>terminal` [capacity] (i64 0 / 1) and the counters `<prefix>pos`, `<prefix>size`.
  void visit_state_whole_capacity(StateVisitor& v, const std::string& prefix);

 private:
  void copy_to(Eigen::Index slot, Eigen::Index column, ReplaySample& out) const;
  void zero_unfilled();
  long capacity_ = 0;
  int obs_dim_ = 0, act_dim_ = 0;
  long pos_ = 0;
  bool full_ = false;
  Eigen::MatrixXf obs_, actions_, next_obs_;  // dim x capacity: one column per transition
  Eigen::VectorXf rewards_, terminated_;
};

}  // namespace rlx
