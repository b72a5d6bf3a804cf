#include "core/learn/running_mean_std.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rlx {
namespace {

// Chan, Golub & LeVeque's pairwise combination, as SB3 update_from_moments.
void combine(Eigen::VectorXd& mean, Eigen::VectorXd& var, double& count, int dim,
             const auto& batch_mean, const auto& batch_var, double batch_count) {
  const double tot = count + batch_count;
  for (int i = 0; i < dim; ++i) {
    const double delta = batch_mean(i) - mean(i);
    const double m_a = var(i) * count;
    const double m_b = batch_var(i) * batch_count;
    const double m2 = m_a + m_b + delta * delta * count * batch_count / tot;
    mean(i) += delta * batch_count / tot;
    var(i) = m2 / tot;
  }
  count = tot;
}

}  // namespace

void RunningMeanStd::update(const Eigen::Ref<const Eigen::MatrixXf>& x) {
  if (x.rows() != mean.size())
    throw std::invalid_argument("RunningMeanStd::update: got " + std::to_string(x.rows()) +
                                " rows, expected " + std::to_string(mean.size()));
  const auto n = x.cols();
  if (n == 0) return;
  // Batch moments in double (np.mean / np.var over axis 0: the population variance).
  constexpr int kMax = 64;
  if (mean.size() > kMax) throw std::invalid_argument("RunningMeanStd: dim > 64");
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1> bm(mean.size()), bv(mean.size());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    double s = 0;
    for (Eigen::Index j = 0; j < n; ++j) s += x(i, j);
    const double m = s / static_cast<double>(n);
    double v = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = x(i, j) - m;
      v += d * d;
    }
    bm(i) = m;
    bv(i) = v / static_cast<double>(n);
  }
  combine(mean, var, count, dim(), bm, bv, static_cast<double>(n));
}

void RunningMeanStd::update(const Eigen::Ref<const Eigen::VectorXd>& samples) {
  if (mean.size() != 1) throw std::invalid_argument("RunningMeanStd: scalar update needs dim 1");
  const auto n = samples.size();
  if (n == 0) return;
  const double m = samples.mean();
  const double v = (samples.array() - m).square().mean();
  Eigen::Matrix<double, 1, 1> bm(m), bv(v);
  combine(mean, var, count, 1, bm, bv, static_cast<double>(n));
}

void RunningMeanStd::visit_state(StateVisitor& v, const std::string& prefix) {
  v.f64(prefix + ".mean", mean.data(), {mean.size()});
  v.f64(prefix + ".var", var.data(), {var.size()});
  v.value(prefix + ".count", count);
}

void normalize_obs(const RunningMeanStd& rms, const Eigen::Ref<const Eigen::MatrixXf>& x,
                   Eigen::Ref<Eigen::MatrixXf> out, double clip_obs, double epsilon) {
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double m = rms.mean(i);
    const double inv = 1.0 / std::sqrt(rms.var(i) + epsilon);
    for (Eigen::Index j = 0; j < x.cols(); ++j)
      out(i, j) = static_cast<float>(std::clamp((x(i, j) - m) * inv, -clip_obs, clip_obs));
  }
}

void RewardNormalizer::apply(Eigen::Ref<Eigen::VectorXf> rewards,
                             const std::vector<std::uint8_t>& done) {
  for (Eigen::Index e = 0; e < rewards.size(); ++e) returns(e) = returns(e) * gamma + rewards(e);
  ret_rms.update(Eigen::Ref<const Eigen::VectorXd>(returns));
  const double inv = 1.0 / std::sqrt(ret_rms.var(0) + 1e-8);
  for (Eigen::Index e = 0; e < rewards.size(); ++e) {
    rewards(e) = static_cast<float>(std::clamp(rewards(e) * inv, -clip_reward, clip_reward));
    if (done[static_cast<std::size_t>(e)]) returns(e) = 0.0;
  }
}

void RewardNormalizer::visit_state(StateVisitor& v, const std::string& prefix) {
  ret_rms.visit_state(v, prefix + ".ret_rms");
  v.f64(prefix + ".returns", returns.data(), {returns.size()});
}

}  // namespace rlx
