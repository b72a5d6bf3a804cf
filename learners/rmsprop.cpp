#include "learners/rmsprop.hpp"

#include <stdexcept>
#include <string>

namespace rlx {

RmsProp::RmsProp(Eigen::Index num_params, RmsPropConfig config)
    : square_avg(nn::Vector<float>::Zero(num_params)), config_(config) {
  if (!(config.lr >= 0) || !(config.eps >= 0) || !(config.alpha >= 0 && config.alpha <= 1))
    throw std::invalid_argument("RmsProp: need lr >= 0, eps >= 0, 0 <= alpha <= 1");
}

void RmsProp::step(nn::VectorRef<float> params, const nn::ConstVectorRef<float>& grad) {
  if (params.size() != square_avg.size() || grad.size() != square_avg.size())
    throw std::invalid_argument("RmsProp::step: optimiser holds " +
                                std::to_string(square_avg.size()) + " parameters, got " +
                                std::to_string(params.size()));
  ++steps;
  const auto a = static_cast<float>(config_.alpha);
  const auto lr = static_cast<float>(config_.lr);
  const auto eps = static_cast<float>(config_.eps);
  auto v = square_avg.array();
  v = a * v + (1.0f - a) * grad.array().square();
  params.array() -= lr * grad.array() / (v.sqrt() + eps);
}

void RmsProp::visit_state(StateVisitor& v, const std::string& prefix) {
  v.f32(prefix + ".square_avg", square_avg.data(), {square_avg.size()});
  v.value(prefix + ".step", steps);
}

}  // namespace rlx
