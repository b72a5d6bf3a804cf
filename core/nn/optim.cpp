#include "core/nn/optim.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace rlx::nn {
namespace {

void check_size(const char* where, Eigen::Index expected, Eigen::Index params, Eigen::Index grad) {
  if (params != expected || grad != expected)
    throw std::invalid_argument(std::string(where) + ": optimiser holds " +
                                std::to_string(expected) + " parameters, got params " +
                                std::to_string(params) + " and grad " + std::to_string(grad));
}

}  // namespace

template <typename Scalar>
Adam<Scalar>::Adam(Eigen::Index num_params, AdamConfig config) : config_(config) {
  if (num_params < 0) throw std::invalid_argument("Adam: negative parameter count");
  if (!(config.lr >= 0) || !(config.eps >= 0) || !(config.beta1 >= 0 && config.beta1 < 1) ||
      !(config.beta2 >= 0 && config.beta2 < 1))
    throw std::invalid_argument("Adam: need lr >= 0, eps >= 0, 0 <= beta1, beta2 < 1");
  state_.m = Vector<Scalar>::Zero(num_params);
  state_.v = Vector<Scalar>::Zero(num_params);
}

template <typename Scalar>
void Adam<Scalar>::step(VectorRef<Scalar> params, const ConstVectorRef<Scalar>& grad) {
  check_size("Adam::step", state_.m.size(), params.size(), grad.size());
  ++state_.step;
  const auto b1 = static_cast<Scalar>(config_.beta1);
  const auto b2 = static_cast<Scalar>(config_.beta2);
  // Bias corrections in double: beta^t for large t loses nothing there.
  const double t = static_cast<double>(state_.step);
  const double bc1 = 1.0 - std::pow(config_.beta1, t);
  const double bc2 = 1.0 - std::pow(config_.beta2, t);
  const auto step_size = static_cast<Scalar>(config_.lr / bc1);
  const auto inv_sqrt_bc2 = static_cast<Scalar>(1.0 / std::sqrt(bc2));
  const auto eps = static_cast<Scalar>(config_.eps);
  // Blocks of 2,048 entries (8 KiB of each of m, v, grad and params, so they stay in L1
  // between the three passes); the same expressions, so the same bits as whole-vector passes,
  // which at 256-256 sizes (67k parameters) went to L2 three times.
  constexpr Eigen::Index kBlock = 2048;
  const Eigen::Index n = params.size();
  Eigen::Index i = 0;
  {
    // One pass over m, v, grad and params, a SIMD packet at a time, with the three
    // expressions below spelled in Eigen's own packet functions in the order Eigen's
    // expression evaluator applies them (its psqrt included, which with EIGEN_FAST_MATH is
    // not libm's), so the bits are the Eigen expressions' bits. The tail of less than one
    // packet goes through the expressions themselves.
    namespace ei = Eigen::internal;
    using Packet = typename ei::packet_traits<Scalar>::type;
    constexpr Eigen::Index kP = ei::unpacket_traits<Packet>::size;
    const Packet vb1 = ei::pset1<Packet>(b1), vc1 = ei::pset1<Packet>(Scalar(1) - b1);
    const Packet vb2 = ei::pset1<Packet>(b2), vc2 = ei::pset1<Packet>(Scalar(1) - b2);
    const Packet vstep = ei::pset1<Packet>(step_size), vinv = ei::pset1<Packet>(inv_sqrt_bc2);
    const Packet veps = ei::pset1<Packet>(eps);
    Scalar* pm = state_.m.data();
    Scalar* pv = state_.v.data();
    Scalar* pp = params.data();
    const Scalar* pg = grad.data();
    if (kP > 1)
      for (; i + kP <= n; i += kP) {
        const Packet g = ei::ploadu<Packet>(pg + i);
        const Packet m = ei::padd(ei::pmul(vb1, ei::ploadu<Packet>(pm + i)), ei::pmul(vc1, g));
        const Packet v =
            ei::padd(ei::pmul(vb2, ei::ploadu<Packet>(pv + i)), ei::pmul(vc2, ei::pmul(g, g)));
        ei::pstoreu(pm + i, m);
        ei::pstoreu(pv + i, v);
        const Packet den = ei::padd(ei::pmul(ei::psqrt(v), vinv), veps);
        ei::pstoreu(pp + i,
                    ei::psub(ei::ploadu<Packet>(pp + i), ei::pdiv(ei::pmul(vstep, m), den)));
      }
  }
  for (; i < n; i += kBlock) {
    const Eigen::Index w = std::min(kBlock, n - i);
    auto m = state_.m.segment(i, w).array();
    auto v = state_.v.segment(i, w).array();
    const auto g = grad.segment(i, w).array();
    m = b1 * m + (Scalar(1) - b1) * g;
    v = b2 * v + (Scalar(1) - b2) * g.square();
    params.segment(i, w).array() -= step_size * m / (v.sqrt() * inv_sqrt_bc2 + eps);
  }
}

template <typename Scalar>
void Adam<Scalar>::set_state(AdamState<Scalar> state) {
  if (state.m.size() != state_.m.size() || state.v.size() != state_.m.size() || state.step < 0)
    throw std::invalid_argument("Adam::set_state: m has " + std::to_string(state.m.size()) +
                                " and v " + std::to_string(state.v.size()) +
                                " entries, the optimiser holds " + std::to_string(state_.m.size()) +
                                " (and step must be >= 0)");
  state_ = std::move(state);
}

template <typename Scalar>
void Adam<Scalar>::reset() {
  state_.m.setZero();
  state_.v.setZero();
  state_.step = 0;
}

template <typename Scalar>
Sgd<Scalar>::Sgd(Eigen::Index num_params, SgdConfig config) : config_(config) {
  if (num_params < 0) throw std::invalid_argument("Sgd: negative parameter count");
  if (!(config.lr >= 0) || !(config.momentum >= 0))
    throw std::invalid_argument("Sgd: need lr >= 0 and momentum >= 0");
  state_.momentum_buffer = Vector<Scalar>::Zero(num_params);
}

template <typename Scalar>
void Sgd<Scalar>::step(VectorRef<Scalar> params, const ConstVectorRef<Scalar>& grad) {
  check_size("Sgd::step", state_.momentum_buffer.size(), params.size(), grad.size());
  const auto lr = static_cast<Scalar>(config_.lr);
  if (config_.momentum == 0.0) {
    params.noalias() -= lr * grad;
  } else {
    // torch initialises the buffer to g on the first step; momentum * 0 + g is the same.
    auto& buf = state_.momentum_buffer;
    buf = static_cast<Scalar>(config_.momentum) * buf + grad;
    params.noalias() -= lr * buf;
  }
  ++state_.step;
}

template <typename Scalar>
void Sgd<Scalar>::set_state(SgdState<Scalar> state) {
  if (state.momentum_buffer.size() != state_.momentum_buffer.size() || state.step < 0)
    throw std::invalid_argument(
        "Sgd::set_state: buffer has " + std::to_string(state.momentum_buffer.size()) +
        " entries, the optimiser holds " + std::to_string(state_.momentum_buffer.size()));
  state_ = std::move(state);
}

template class Adam<float>;
template class Adam<double>;
template class Sgd<float>;
template class Sgd<double>;

}  // namespace rlx::nn
