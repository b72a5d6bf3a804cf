#pragma once
// Optimisers on flat parameter vectors (Mlp::params() / Mlp::grad()), with PyTorch's update
// rules so that hyper-parameters carry over from Stable-Baselines3 and CleanRL.
//
// Adam (torch.optim.Adam, amsgrad=False, weight_decay=0), step t = 1, 2, ...:
//   m = beta1 m + (1 - beta1) g,   v = beta2 v + (1 - beta2) g^2
//   p -= (lr / (1 - beta1^t)) * m / (sqrt(v) / sqrt(1 - beta2^t) + eps)
// SGD (torch.optim.SGD, dampening 0, no Nesterov):
//   momentum = 0: p -= lr g;   else buf = momentum buf + g (buf = g on the first step), p -= lr buf
// The state (m, v, t / the momentum buffer) is public data for checkpoints; a checkpoint
// restores it with set_state(), which checks the sizes.
#include <cstdint>

#include "core/nn/types.hpp"

namespace rlx::nn {

struct AdamConfig {
  double lr = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
};

template <typename Scalar>
struct AdamState {
  Vector<Scalar> m;
  Vector<Scalar> v;
  std::int64_t step = 0;  // number of updates taken
};

template <typename Scalar>
class Adam {
 public:
  Adam() = default;
  Adam(Eigen::Index num_params, AdamConfig config);

  // One update of params from grad (both num_params long). Allocation-free.
  void step(VectorRef<Scalar> params, const ConstVectorRef<Scalar>& grad);

  const AdamConfig& config() const { return config_; }
  void set_lr(double lr) { config_.lr = lr; }  // for schedules (e.g. PPO's linear annealing)
  const AdamState<Scalar>& state() const { return state_; }
  void set_state(AdamState<Scalar> state);
  void reset();  // zero moments and step count

 private:
  AdamConfig config_;
  AdamState<Scalar> state_;
};

struct SgdConfig {
  double lr = 1e-2;
  double momentum = 0.0;
};

template <typename Scalar>
struct SgdState {
  Vector<Scalar> momentum_buffer;
  std::int64_t step = 0;
};

template <typename Scalar>
class Sgd {
 public:
  Sgd() = default;
  Sgd(Eigen::Index num_params, SgdConfig config);

  void step(VectorRef<Scalar> params, const ConstVectorRef<Scalar>& grad);

  const SgdConfig& config() const { return config_; }
  void set_lr(double lr) { config_.lr = lr; }
  const SgdState<Scalar>& state() const { return state_; }
  void set_state(SgdState<Scalar> state);

 private:
  SgdConfig config_;
  SgdState<Scalar> state_;
};

extern template class Adam<float>;
extern template class Adam<double>;
extern template class Sgd<float>;
extern template class Sgd<double>;

}  // namespace rlx::nn
