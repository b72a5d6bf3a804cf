#pragma once
// Regression losses with PyTorch's reduction='mean' (the mean over EVERY element of the
// (out x batch) prediction, which is the mean over the batch for a scalar output). Each
// returns the loss and writes dL/dprediction into grad (resized to pred's shape; no
// allocation when the shape is unchanged). With d = pred - target and N elements:
//   mse         mean(d^2)                                     dL/dpred = 2 d / N
//   mae         mean(|d|)                        (nn.L1Loss)  dL/dpred = sign(d) / N
//   huber       0.5 d^2 if |d| <= delta, else delta (|d| - 0.5 delta)   (nn.HuberLoss)
//   smooth_l1   0.5 d^2 / beta if |d| < beta, else |d| - 0.5 beta       (nn.SmoothL1Loss)
// Huber and smooth L1 coincide at delta = beta = 1 (the defaults; DQN's loss).
// sign(0) = 0, as torch.sign.
#include <string>
#include <string_view>
#include <type_traits>

#include "core/nn/types.hpp"

namespace rlx::nn {

enum class Loss { kHuber, kMae, kMse, kSmoothL1 };

// "huber", "mae", "mse", "smooth_l1"; an unknown name throws listing them.
Loss loss_from_name(std::string_view name);
std::string to_string(Loss loss);
std::string loss_names();

// Inputs are taken by Eigen::Ref (any column-major block binds without a copy); Scalar is
// deduced from grad only, so mse_loss(pred, target, grad) needs no template argument.
template <typename Scalar>
using InRef = std::type_identity_t<ConstMatrixRef<Scalar>>;

template <typename Scalar>
Scalar mse_loss(const InRef<Scalar>& pred, const InRef<Scalar>& target, Matrix<Scalar>& grad);
template <typename Scalar>
Scalar mae_loss(const InRef<Scalar>& pred, const InRef<Scalar>& target, Matrix<Scalar>& grad);
template <typename Scalar>
Scalar huber_loss(const InRef<Scalar>& pred, const InRef<Scalar>& target, Matrix<Scalar>& grad,
                  std::type_identity_t<Scalar> delta = Scalar(1));
template <typename Scalar>
Scalar smooth_l1_loss(const InRef<Scalar>& pred, const InRef<Scalar>& target, Matrix<Scalar>& grad,
                      std::type_identity_t<Scalar> beta = Scalar(1));

// Dispatch by kind, with delta = beta = 1 (for a learner configured by name).
template <typename Scalar>
Scalar compute_loss(Loss loss, const InRef<Scalar>& pred, const InRef<Scalar>& target,
                    Matrix<Scalar>& grad);

}  // namespace rlx::nn
