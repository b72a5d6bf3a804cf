#pragma once
// SAC (Haarnoja et al. 2018, "Soft Actor-Critic Algorithms and Applications",
// arXiv:1812.05905) as Stable-Baselines3 implements it: twin Q networks with Polyak target
// copies, a tanh-squashed diagonal Gaussian actor (log_std clamped to [-20, 2]) and the
// automatically tuned entropy coefficient. sac_spec() is declared in learners/specs.hpp.
#include "learners/off_policy_common.hpp"

namespace rlx::sac {

// SB3 constants (stable_baselines3/sac/policies.py, common/distributions.py).
inline constexpr float kLogStdMin = -20.0f;
inline constexpr float kLogStdMax = 2.0f;
inline constexpr float kTanhEps = 1e-6f;  // TanhBijector: log(1 - tanh(u)^2 + eps)

// The actor's raw output (2 act_dim x n: mean rows, then unclamped log_std rows) turned into
// a = tanh(mu + std * eps) with eps ~ N(0, I) from rng, and
// log pi(a|s) = sum_j [log N(u_j; mu_j, std_j) - log(1 - a_j^2 + kTanhEps)]  (SAC appendix C,
// eq. 21). Writes eps, a (act_dim x n), logp (1 x n). Allocation-free once shaped.
void sample_squashed(const Eigen::MatrixXf& out, Rng& rng, Eigen::MatrixXf& eps, Eigen::MatrixXf& a,
                     Eigen::MatrixXf& logp);

// Back-propagation of J = alpha_w * sum_b log pi(a_b|s_b) + sum_{j,b} dj_da(j,b) a(j,b)
// (a, log pi from sample_squashed with its eps held fixed: the reparameterisation trick) to
// the actor's raw output: writes dout (2 act_dim x n). dj_da carries the critic part of the
// SAC actor loss (-dQ/da / B) and alpha_w = alpha / B. Through u = mu + std eps, a = tanh(u):
//   dJ/du     = (dj_da + alpha_w 2a / (1 - a^2 + kTanhEps)) (1 - a^2)
//   dJ/dmu    = dJ/du
//   dJ/dlogstd = dJ/du std eps - alpha_w   (log N's own terms depend on log_std only through
//               -log std once u - mu = std eps is substituted), 0 where the clamp is active.
void squashed_backward(const Eigen::MatrixXf& out, const Eigen::MatrixXf& eps,
                       const Eigen::MatrixXf& a, const Eigen::MatrixXf& dj_da, float alpha_w,
                       Eigen::MatrixXf& dout);

}  // namespace rlx::sac
