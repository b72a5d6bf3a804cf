#include "core/learn/rollout_buffer.hpp"

#include <stdexcept>

namespace rlx {

RolloutBuffer::RolloutBuffer(int n_steps_, int n_envs_, int obs_dim_, int act_dim_)
    : n_steps(n_steps_), n_envs(n_envs_), obs_dim(obs_dim_), act_dim(act_dim_) {
  if (n_steps <= 0 || n_envs <= 0 || obs_dim <= 0 || act_dim <= 0)
    throw std::invalid_argument("RolloutBuffer: all sizes must be positive");
  const int n = size();
  obs = Eigen::MatrixXf::Zero(obs_dim, n);
  actions = Eigen::MatrixXf::Zero(act_dim, n);
  rewards = values = log_probs = advantages = returns = Eigen::VectorXf::Zero(n);
  episode_end.assign(static_cast<std::size_t>(n), 0);
}

void compute_gae(RolloutBuffer& buf, const Eigen::Ref<const Eigen::VectorXf>& last_values,
                 float gamma, float gae_lambda) {
  const int E = buf.n_envs;
  if (last_values.size() != E)
    throw std::invalid_argument("compute_gae: last_values needs one entry per env");
  for (int e = 0; e < E; ++e) {
    float gae = 0.0f;
    for (int t = buf.pos - 1; t >= 0; --t) {
      const int i = t * E + e;
      const float next_value = t == buf.pos - 1 ? last_values(e) : buf.values(i + E);
      const float not_end = buf.episode_end[static_cast<std::size_t>(i)] ? 0.0f : 1.0f;
      const float delta = buf.rewards(i) + gamma * next_value * not_end - buf.values(i);
      gae = delta + gamma * gae_lambda * not_end * gae;
      buf.advantages(i) = gae;
      buf.returns(i) = gae + buf.values(i);
    }
  }
}

void RolloutBuffer::save(TensorStore& out, const std::string& p) const {
  const auto n = static_cast<std::int64_t>(size());
  out.put_int(p + ".pos", pos);
  out.put_f32(p + ".obs", obs.data(), {n, obs_dim});
  out.put_f32(p + ".actions", actions.data(), {n, act_dim});
  out.put_f32(p + ".rewards", rewards.data(), {n});
  out.put_f32(p + ".values", values.data(), {n});
  out.put_f32(p + ".log_probs", log_probs.data(), {n});
  out.put_f32(p + ".advantages", advantages.data(), {n});
  out.put_f32(p + ".returns", returns.data(), {n});
  std::vector<std::int64_t> ends(episode_end.begin(), episode_end.end());
  out.put_i64(p + ".episode_end", ends.data(), {n});
}

void RolloutBuffer::load(const TensorStore& in, const std::string& p) {
  const auto n = static_cast<std::size_t>(size());
  const auto stored_pos = in.get_int(p + ".pos");
  if (stored_pos < 0 || stored_pos > n_steps)
    throw std::runtime_error("checkpoint tensor '" + p + ".pos' is out of range");
  pos = static_cast<int>(stored_pos);
  in.get_f32(p + ".obs", obs.data(), n * static_cast<std::size_t>(obs_dim));
  in.get_f32(p + ".actions", actions.data(), n * static_cast<std::size_t>(act_dim));
  in.get_f32(p + ".rewards", rewards.data(), n);
  in.get_f32(p + ".values", values.data(), n);
  in.get_f32(p + ".log_probs", log_probs.data(), n);
  in.get_f32(p + ".advantages", advantages.data(), n);
  in.get_f32(p + ".returns", returns.data(), n);
  std::vector<std::int64_t> ends(n);
  in.get_i64(p + ".episode_end", ends.data(), n);
  for (std::size_t i = 0; i < n; ++i) episode_end[i] = static_cast<std::uint8_t>(ends[i] != 0);
}

}  // namespace rlx
