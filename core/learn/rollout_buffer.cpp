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

void RolloutBuffer::visit_state(StateVisitor& v, const std::string& p) {
  const auto n = static_cast<std::int64_t>(size());
  v.value(p + ".pos", pos);
  if (v.loading() && (pos < 0 || pos > n_steps))
    throw std::runtime_error("checkpoint tensor '" + p + ".pos' is out of range");
  v.f32(p + ".obs", obs.data(), {n, obs_dim});
  v.f32(p + ".actions", actions.data(), {n, act_dim});
  v.f32(p + ".rewards", rewards.data(), {n});
  v.f32(p + ".values", values.data(), {n});
  v.f32(p + ".log_probs", log_probs.data(), {n});
  v.f32(p + ".advantages", advantages.data(), {n});
  v.f32(p + ".returns", returns.data(), {n});
  std::vector<std::int64_t> ends(episode_end.begin(), episode_end.end());
  v.i64(p + ".episode_end", ends.data(), {n});
  if (v.loading())
    for (std::size_t i = 0; i < ends.size(); ++i)
      episode_end[i] = static_cast<std::uint8_t>(ends[i] != 0);
}

}  // namespace rlx
