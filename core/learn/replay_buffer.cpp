#include "core/learn/replay_buffer.hpp"

#include <stdexcept>

namespace rlx {

ReplayBuffer::ReplayBuffer(long capacity, int obs_dim, int act_dim)
    : capacity_(capacity), obs_dim_(obs_dim), act_dim_(act_dim) {
  if (capacity < 1 || obs_dim < 1 || act_dim < 1)
    throw std::invalid_argument("ReplayBuffer: capacity " + std::to_string(capacity) +
                                ", obs_dim " + std::to_string(obs_dim) + ", act_dim " +
                                std::to_string(act_dim) + " must all be positive");
  // Eigen leaves the storage uninitialised: a 1e6-transition buffer costs nothing until used.
  obs_.resize(obs_dim, capacity);
  next_obs_.resize(obs_dim, capacity);
  actions_.resize(act_dim, capacity);
  rewards_.resize(capacity);
  terminated_.resize(capacity);
}

void ReplayBuffer::add(const float* obs, const float* action, float reward, const float* next_obs,
                       bool terminated) {
  if (capacity_ == 0) throw std::logic_error("ReplayBuffer::add on a default-constructed buffer");
  obs_.col(pos_) = Eigen::Map<const Eigen::VectorXf>(obs, obs_dim_);
  next_obs_.col(pos_) = Eigen::Map<const Eigen::VectorXf>(next_obs, obs_dim_);
  actions_.col(pos_) = Eigen::Map<const Eigen::VectorXf>(action, act_dim_);
  rewards_(pos_) = reward;
  terminated_(pos_) = terminated ? 1.0f : 0.0f;
  if (++pos_ == capacity_) {
    full_ = true;
    pos_ = 0;
  }
}

void ReplayBuffer::sample(int batch, Rng& rng, ReplaySample& out) const {
  const long n = size();
  if (n == 0) throw std::logic_error("ReplayBuffer::sample from an empty buffer");
  if (batch < 1) throw std::invalid_argument("ReplayBuffer::sample: batch must be positive");
  out.obs.resize(obs_dim_, batch);  // no-ops (no allocation) once the shapes are set
  out.next_obs.resize(obs_dim_, batch);
  out.actions.resize(act_dim_, batch);
  out.rewards.resize(1, batch);
  out.terminated.resize(1, batch);
  for (int b = 0; b < batch; ++b)
    copy_to(static_cast<Eigen::Index>(rng.uniform_index(static_cast<std::uint64_t>(n))), b, out);
}

void ReplayBuffer::gather(const std::vector<long>& indices, ReplaySample& out) const {
  const auto batch = static_cast<Eigen::Index>(indices.size());
  out.obs.resize(obs_dim_, batch);
  out.next_obs.resize(obs_dim_, batch);
  out.actions.resize(act_dim_, batch);
  out.rewards.resize(1, batch);
  out.terminated.resize(1, batch);
  for (Eigen::Index b = 0; b < batch; ++b) {
    const long i = indices[static_cast<std::size_t>(b)];
    if (i < 0 || i >= size())
      throw std::out_of_range("ReplayBuffer::gather: slot " + std::to_string(i) + " of " +
                              std::to_string(size()));
    copy_to(i, b, out);
  }
}

void ReplayBuffer::copy_to(Eigen::Index i, Eigen::Index b, ReplaySample& out) const {
  out.obs.col(b) = obs_.col(i);
  out.next_obs.col(b) = next_obs_.col(i);
  out.actions.col(b) = actions_.col(i);
  out.rewards(0, b) = rewards_(i);
  out.terminated(0, b) = terminated_(i);
}

void ReplayBuffer::visit_state(StateVisitor& v, const std::string& prefix) {
  std::int64_t cap = capacity_, pos = pos_;
  bool full = full_;
  v.value(prefix + "capacity", cap);
  if (cap != capacity_)
    throw std::runtime_error("checkpoint tensor '" + prefix + "capacity' is " +
                             std::to_string(cap) + ", this learner's buffer_size is " +
                             std::to_string(capacity_));
  v.value(prefix + "pos", pos);
  v.value(prefix + "full", full);
  if (pos < 0 || pos >= capacity_)
    throw std::runtime_error("checkpoint tensor '" + prefix + "pos' = " + std::to_string(pos) +
                             " is outside [0, " + std::to_string(capacity_) + ")");
  // Column-major (dim x n) memory is row-major (n x dim): one row per transition.
  const std::int64_t n = full ? capacity_ : pos;
  v.f32(prefix + "obs", obs_.data(), {n, obs_dim_});
  v.f32(prefix + "actions", actions_.data(), {n, act_dim_});
  v.f32(prefix + "rewards", rewards_.data(), {n});
  v.f32(prefix + "next_obs", next_obs_.data(), {n, obs_dim_});
  v.f32(prefix + "terminated", terminated_.data(), {n});
  pos_ = pos;
  full_ = full;
}

void ReplayBuffer::zero_unfilled() {
  const Eigen::Index rest = capacity_ - size();
  obs_.rightCols(rest).setZero();
  next_obs_.rightCols(rest).setZero();
  actions_.rightCols(rest).setZero();
  rewards_.tail(rest).setZero();
  terminated_.tail(rest).setZero();
}

void ReplayBuffer::visit_state_whole_capacity(StateVisitor& v, const std::string& prefix) {
  if (act_dim_ != 1)
    throw std::logic_error("ReplayBuffer: the whole-capacity layout holds one action entry");
  if (!v.loading()) zero_unfilled();  // the storage is uninitialised beyond size()
  const std::int64_t cap = capacity_;
  v.f32(prefix + "obs", obs_.data(), {cap, obs_dim_});
  v.f32(prefix + "next_obs", next_obs_.data(), {cap, obs_dim_});
  v.f32(prefix + "action", actions_.data(), {cap});
  v.f32(prefix + "reward", rewards_.data(), {cap});
  std::vector<std::int64_t> term(static_cast<std::size_t>(cap));
  for (std::size_t i = 0; i < term.size(); ++i)
    term[i] = terminated_(static_cast<Eigen::Index>(i)) != 0.0f;
  v.i64(prefix + "terminal", term.data(), {cap});
  std::int64_t pos = pos_, size = this->size();
  v.value(prefix + "pos", pos);
  v.value(prefix + "size", size);
  if (pos < 0 || pos >= capacity_ || size < 0 || size > capacity_ ||
      (size < capacity_ && size != pos))
    throw std::runtime_error("checkpoint tensors '" + prefix + "pos' = " + std::to_string(pos) +
                             " and '" + prefix + "size' = " + std::to_string(size) +
                             " are not a ring position and fill of capacity " +
                             std::to_string(capacity_));
  for (std::size_t i = 0; i < term.size(); ++i)
    terminated_(static_cast<Eigen::Index>(i)) = term[i] != 0 ? 1.0f : 0.0f;
  pos_ = pos;
  full_ = size == capacity_;
}

}  // namespace rlx
