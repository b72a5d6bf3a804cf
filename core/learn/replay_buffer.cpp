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

void ReplayBuffer::save(TensorStore& store, const std::string& prefix) const {
  const std::int64_t n = size();
  store.put_int(prefix + "capacity", capacity_);
  store.put_int(prefix + "pos", pos_);
  store.put_int(prefix + "full", full_ ? 1 : 0);
  // Column-major (dim x n) memory is row-major (n x dim): one row per transition.
  store.put_f32(prefix + "obs", obs_.data(), {n, obs_dim_});
  store.put_f32(prefix + "actions", actions_.data(), {n, act_dim_});
  store.put_f32(prefix + "rewards", rewards_.data(), {n});
  store.put_f32(prefix + "next_obs", next_obs_.data(), {n, obs_dim_});
  store.put_f32(prefix + "terminated", terminated_.data(), {n});
}

void ReplayBuffer::load(const TensorStore& store, const std::string& prefix) {
  const std::int64_t cap = store.get_int(prefix + "capacity");
  if (cap != capacity_)
    throw std::runtime_error("checkpoint tensor '" + prefix + "capacity' is " +
                             std::to_string(cap) + ", this learner's buffer_size is " +
                             std::to_string(capacity_));
  const std::int64_t pos = store.get_int(prefix + "pos");
  const bool full = store.get_int(prefix + "full") != 0;
  if (pos < 0 || pos >= capacity_)
    throw std::runtime_error("checkpoint tensor '" + prefix + "pos' = " + std::to_string(pos) +
                             " is outside [0, " + std::to_string(capacity_) + ")");
  const std::size_t n = full ? static_cast<std::size_t>(capacity_) : static_cast<std::size_t>(pos);
  store.get_f32(prefix + "obs", obs_.data(), n * static_cast<std::size_t>(obs_dim_));
  store.get_f32(prefix + "actions", actions_.data(), n * static_cast<std::size_t>(act_dim_));
  store.get_f32(prefix + "rewards", rewards_.data(), n);
  store.get_f32(prefix + "next_obs", next_obs_.data(), n * static_cast<std::size_t>(obs_dim_));
  store.get_f32(prefix + "terminated", terminated_.data(), n);
  pos_ = pos;
  full_ = full;
}

}  // namespace rlx
