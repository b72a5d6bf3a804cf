#pragma once
// RMSprop with torch.optim.RMSprop's update (centered=False, momentum=0, weight_decay=0),
// which is what SB3's A2C uses (use_rms_prop=True: alpha 0.99, eps rms_prop_eps = 1e-5):
//   v = alpha v + (1 - alpha) g^2
//   p -= lr g / (sqrt(v) + eps)          (eps OUTSIDE the square root, as PyTorch)
// core/nn has Adam and SGD only, so it lives beside its one user.
#include <cstdint>
#include <string>

#include "core/learn/state_visitor.hpp"
#include "core/nn/types.hpp"

namespace rlx {

struct RmsPropConfig {
  double lr = 7e-4;
  double alpha = 0.99;
  double eps = 1e-5;
};

class RmsProp {
 public:
  RmsProp() = default;
  RmsProp(Eigen::Index num_params, RmsPropConfig config);

  // One update; allocation-free.
  void step(nn::VectorRef<float> params, const nn::ConstVectorRef<float>& grad);

  const RmsPropConfig& config() const { return config_; }
  void set_lr(double lr) { config_.lr = lr; }
  // `<prefix>.square_avg` (f32 [n]) and `<prefix>.step`.
  void visit_state(StateVisitor& v, const std::string& prefix);
  // State for checkpoints.
  nn::Vector<float> square_avg;
  std::int64_t steps = 0;

 private:
  RmsPropConfig config_;
};

}  // namespace rlx
