#include "core/nn/param_ops.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rlx::nn {
namespace {

// sum of x_i^2 in double over 32 partial sums (lane l takes i = l, l + 32, ...), added in a
// fixed order at the end: the same bits on every run of a binary. One running sum (Eigen's
// squaredNorm of a cast, which it does not vectorise) waits 4 cycles per element on the add
// latency; this loop is independent across lanes, so GCC keeps 32 sums in 4 registers
// (the crane's PPO 2 x 256: a fifth of its update was this loop). The order differs from one
// running sum only in the rounding of a double, far below the float coefficient it feeds.
template <typename Scalar>
double sum_of_squares(const Scalar* x, Eigen::Index n) {
  constexpr int kLanes = 32;
  double acc[kLanes] = {};
  Eigen::Index i = 0;
  for (; i + kLanes <= n; i += kLanes)
    for (int l = 0; l < kLanes; ++l) {
      const auto v = static_cast<double>(x[i + l]);
      acc[l] += v * v;
    }
  for (int l = 0; i + l < n; ++l) {
    const auto v = static_cast<double>(x[i + l]);
    acc[l] += v * v;
  }
  double sum = 0.0;
  for (const double a : acc) sum += a;
  return sum;
}

template <typename Scalar>
Scalar clip_many(std::initializer_list<Vector<Scalar>*> grads, Scalar max_norm) {
  if (!(max_norm > Scalar(0))) throw std::invalid_argument("clip_grad_norm: max_norm must be > 0");
  double sq = 0.0;
  for (const Vector<Scalar>* g : grads) sq += sum_of_squares(g->data(), g->size());
  const double norm = std::sqrt(sq);
  const double coef = static_cast<double>(max_norm) / (norm + 1e-6);
  if (coef < 1.0)
    for (Vector<Scalar>* g : grads) *g *= static_cast<Scalar>(coef);
  return static_cast<Scalar>(norm);
}

template <typename Scalar>
Scalar clip_one(VectorRef<Scalar> grad, Scalar max_norm) {
  if (!(max_norm > Scalar(0))) throw std::invalid_argument("clip_grad_norm: max_norm must be > 0");
  const double norm = std::sqrt(sum_of_squares(grad.data(), grad.size()));
  const double coef = static_cast<double>(max_norm) / (norm + 1e-6);
  if (coef < 1.0) grad *= static_cast<Scalar>(coef);
  return static_cast<Scalar>(norm);
}

template <typename Scalar>
void polyak(VectorRef<Scalar> target, const ConstVectorRef<Scalar>& source, Scalar tau) {
  if (target.size() != source.size())
    throw std::invalid_argument("polyak_update: target has " + std::to_string(target.size()) +
                                " parameters, source " + std::to_string(source.size()));
  if (!(tau >= Scalar(0) && tau <= Scalar(1)))
    throw std::invalid_argument("polyak_update: tau must lie in [0, 1], got " +
                                std::to_string(tau));
  target = (Scalar(1) - tau) * target + tau * source;
}

}  // namespace

float clip_grad_norm(VectorRef<float> grad, float max_norm) { return clip_one(grad, max_norm); }
double clip_grad_norm(VectorRef<double> grad, double max_norm) { return clip_one(grad, max_norm); }
float clip_grad_norm(std::initializer_list<Vector<float>*> grads, float max_norm) {
  return clip_many(grads, max_norm);
}
double clip_grad_norm(std::initializer_list<Vector<double>*> grads, double max_norm) {
  return clip_many(grads, max_norm);
}

void polyak_update(VectorRef<float> target, const ConstVectorRef<float>& source, float tau) {
  polyak(target, source, tau);
}
void polyak_update(VectorRef<double> target, const ConstVectorRef<double>& source, double tau) {
  polyak(target, source, tau);
}

template <typename Scalar>
void polyak_update(Mlp<Scalar>& target, const Mlp<Scalar>& source,
                   std::type_identity_t<Scalar> tau) {
  if (!same_shape(target, source))
    throw std::invalid_argument("polyak_update: target " + target.describe() + " and source " +
                                source.describe() + " differ in shape");
  polyak<Scalar>(target.params(), source.params(), tau);
}

template void polyak_update<float>(Mlp<float>&, const Mlp<float>&, float);
template void polyak_update<double>(Mlp<double>&, const Mlp<double>&, double);

}  // namespace rlx::nn
