#include "core/nn/loss.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rlx::nn {
namespace {

constexpr std::array<std::pair<std::string_view, Loss>, 4> kLosses{{
    {"huber", Loss::kHuber},
    {"mae", Loss::kMae},
    {"mse", Loss::kMse},
    {"smooth_l1", Loss::kSmoothL1},
}};

template <typename Scalar>
void check_shapes(const char* where, const ConstMatrixRef<Scalar>& pred,
                  const ConstMatrixRef<Scalar>& target) {
  if (pred.rows() != target.rows() || pred.cols() != target.cols() || pred.size() == 0)
    throw std::invalid_argument(
        std::string(where) + ": prediction is " + std::to_string(pred.rows()) + " x " +
        std::to_string(pred.cols()) + ", target is " + std::to_string(target.rows()) + " x " +
        std::to_string(target.cols()) + "; they must match and be non-empty");
}

// The mean over all elements of a loss that is applied per element: term(d) of d = pred -
// target returns {loss_i, dloss_i / dpred_i / n}; grad holds the second parts.
template <typename Scalar, typename Term>
Scalar elementwise_mean_loss(const InRef<Scalar>& pred, const InRef<Scalar>& target,
                             Matrix<Scalar>& grad, Term term) {
  grad.resize(pred.rows(), pred.cols());
  Scalar sum = 0;
  for (Eigen::Index j = 0; j < pred.cols(); ++j)
    for (Eigen::Index i = 0; i < pred.rows(); ++i) {
      const auto [loss, g] = term(pred(i, j) - target(i, j));
      sum += loss;
      grad(i, j) = g;
    }
  return sum / static_cast<Scalar>(pred.size());
}

}  // namespace

Loss loss_from_name(std::string_view name) {
  for (const auto& [n, l] : kLosses)
    if (n == name) return l;
  throw std::invalid_argument("unknown loss '" + std::string(name) + "'; valid: " + loss_names());
}

std::string to_string(Loss loss) {
  for (const auto& [n, l] : kLosses)
    if (l == loss) return std::string(n);
  return "unknown";
}

std::string loss_names() {
  std::string out;
  for (const auto& [n, l] : kLosses) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

template <typename Scalar>
Scalar mse_loss(const InRef<Scalar>& pred, const InRef<Scalar>& target, Matrix<Scalar>& grad) {
  check_shapes<Scalar>("mse_loss", pred, target);
  const Scalar n = static_cast<Scalar>(pred.size());
  grad.resize(pred.rows(), pred.cols());
  grad = pred - target;  // d, reused for the value
  const Scalar value = grad.squaredNorm() / n;
  grad *= Scalar(2) / n;
  return value;
}

template <typename Scalar>
Scalar mae_loss(const InRef<Scalar>& pred, const InRef<Scalar>& target, Matrix<Scalar>& grad) {
  check_shapes<Scalar>("mae_loss", pred, target);
  const Scalar n = static_cast<Scalar>(pred.size());
  grad.resize(pred.rows(), pred.cols());
  grad = pred - target;
  const Scalar value = grad.cwiseAbs().sum() / n;
  grad = grad.array().sign() / n;
  return value;
}

template <typename Scalar>
Scalar huber_loss(const InRef<Scalar>& pred, const InRef<Scalar>& target, Matrix<Scalar>& grad,
                  std::type_identity_t<Scalar> delta) {
  check_shapes<Scalar>("huber_loss", pred, target);
  if (!(delta > Scalar(0))) throw std::invalid_argument("huber_loss: delta must be positive");
  const Scalar n = static_cast<Scalar>(pred.size());
  return elementwise_mean_loss<Scalar>(
      pred, target, grad, [&](Scalar d) -> std::pair<Scalar, Scalar> {
        const Scalar a = std::abs(d);
        if (a <= delta) return {Scalar(0.5) * d * d, d / n};
        return {delta * (a - Scalar(0.5) * delta), (d > 0 ? delta : -delta) / n};
      });
}

template <typename Scalar>
Scalar smooth_l1_loss(const InRef<Scalar>& pred, const InRef<Scalar>& target, Matrix<Scalar>& grad,
                      std::type_identity_t<Scalar> beta) {
  check_shapes<Scalar>("smooth_l1_loss", pred, target);
  if (!(beta > Scalar(0))) throw std::invalid_argument("smooth_l1_loss: beta must be positive");
  const Scalar n = static_cast<Scalar>(pred.size());
  return elementwise_mean_loss<Scalar>(
      pred, target, grad, [&](Scalar d) -> std::pair<Scalar, Scalar> {
        const Scalar a = std::abs(d);
        if (a < beta) return {Scalar(0.5) * d * d / beta, d / (beta * n)};
        return {a - Scalar(0.5) * beta, (d > 0 ? Scalar(1) : Scalar(-1)) / n};
      });
}

template <typename Scalar>
Scalar compute_loss(Loss loss, const InRef<Scalar>& pred, const InRef<Scalar>& target,
                    Matrix<Scalar>& grad) {
  switch (loss) {
    case Loss::kHuber:
      return huber_loss<Scalar>(pred, target, grad);
    case Loss::kMae:
      return mae_loss<Scalar>(pred, target, grad);
    case Loss::kMse:
      return mse_loss<Scalar>(pred, target, grad);
    case Loss::kSmoothL1:
      return smooth_l1_loss<Scalar>(pred, target, grad);
  }
  throw std::invalid_argument("compute_loss: unknown loss kind");
}

#define RLX_NN_LOSS_INSTANTIATE(S)                                                                 \
  template S mse_loss<S>(const ConstMatrixRef<S>&, const ConstMatrixRef<S>&, Matrix<S>&);          \
  template S mae_loss<S>(const ConstMatrixRef<S>&, const ConstMatrixRef<S>&, Matrix<S>&);          \
  template S huber_loss<S>(const ConstMatrixRef<S>&, const ConstMatrixRef<S>&, Matrix<S>&, S);     \
  template S smooth_l1_loss<S>(const ConstMatrixRef<S>&, const ConstMatrixRef<S>&, Matrix<S>&, S); \
  template S compute_loss<S>(Loss, const ConstMatrixRef<S>&, const ConstMatrixRef<S>&, Matrix<S>&);
RLX_NN_LOSS_INSTANTIATE(float)
RLX_NN_LOSS_INSTANTIATE(double)
#undef RLX_NN_LOSS_INSTANTIATE

}  // namespace rlx::nn
