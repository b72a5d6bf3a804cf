#pragma once
// Running mean and variance of a vector stream, and the observation / reward normalisation
// that Stable-Baselines3's VecNormalize builds on it (stable_baselines3/common/running_mean_std.py
// and vec_env/vec_normalize.py):
//   batch update by Chan et al.'s parallel algorithm, count starting at 1e-4 (SB3's epsilon),
//   obs_norm = clip((obs - mean) / sqrt(var + 1e-8), -clip_obs, clip_obs), clip_obs = 10,
//   reward normalisation by the running std of the discounted return (no mean subtraction).
// State is kept in double, as numpy does; the statistics go into checkpoints.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "core/learn/state_visitor.hpp"

namespace rlx {

struct RunningMeanStd {
  Eigen::VectorXd mean;
  Eigen::VectorXd var;
  double count = 1e-4;  // SB3 RunningMeanStd(epsilon=1e-4): a prior of near-zero weight

  RunningMeanStd() = default;
  explicit RunningMeanStd(int dim)
      : mean(Eigen::VectorXd::Zero(dim)), var(Eigen::VectorXd::Ones(dim)) {}

  int dim() const { return static_cast<int>(mean.size()); }
  // One batch: `x` is (dim x n), one sample per column. Allocation-free.
  void update(const Eigen::Ref<const Eigen::MatrixXf>& x);
  // Scalar samples (the reward normaliser): dim must be 1.
  void update(const Eigen::Ref<const Eigen::VectorXd>& samples);

  // `<prefix>.mean`, `<prefix>.var` (f64 [dim]) and `<prefix>.count`.
  void visit_state(StateVisitor& v, const std::string& prefix);
};

// VecNormalize's observation half: out = clip((x - mean) / sqrt(var + eps), -clip, clip).
// x and out are (dim x n) and may alias.
void normalize_obs(const RunningMeanStd& rms, const Eigen::Ref<const Eigen::MatrixXf>& x,
                   Eigen::Ref<Eigen::MatrixXf> out, double clip_obs = 10.0, double epsilon = 1e-8);

// VecNormalize's reward half, per env: ret = gamma * ret + r; update the return statistics;
// r_norm = clip(r / sqrt(var_ret + eps), -clip_reward, clip_reward); ret = 0 where the
// episode ended.
struct RewardNormalizer {
  RunningMeanStd ret_rms{1};
  Eigen::VectorXd returns;  // discounted return so far, per env
  double gamma = 0.99;
  double clip_reward = 10.0;

  RewardNormalizer() = default;
  RewardNormalizer(int n_envs, double gamma_)
      : returns(Eigen::VectorXd::Zero(n_envs)), gamma(gamma_) {}
  // rewards in, normalised rewards out (n_envs); `done` per env.
  void apply(Eigen::Ref<Eigen::VectorXf> rewards, const std::vector<std::uint8_t>& done);

  // `<prefix>.ret_rms.*` and `<prefix>.returns` (f64 [n_envs]).
  void visit_state(StateVisitor& v, const std::string& prefix);
};

}  // namespace rlx
