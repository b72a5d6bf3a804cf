#include "core/nn/param_ops.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rlx::nn {
namespace {

template <typename Scalar>
Scalar clip_many(std::initializer_list<Vector<Scalar>*> grads, Scalar max_norm) {
  if (!(max_norm > Scalar(0))) throw std::invalid_argument("clip_grad_norm: max_norm must be > 0");
  double sq = 0.0;
  for (const Vector<Scalar>* g : grads) sq += g->template cast<double>().squaredNorm();
  const double norm = std::sqrt(sq);
  const double coef = static_cast<double>(max_norm) / (norm + 1e-6);
  if (coef < 1.0)
    for (Vector<Scalar>* g : grads) *g *= static_cast<Scalar>(coef);
  return static_cast<Scalar>(norm);
}

template <typename Scalar>
Scalar clip_one(VectorRef<Scalar> grad, Scalar max_norm) {
  if (!(max_norm > Scalar(0))) throw std::invalid_argument("clip_grad_norm: max_norm must be > 0");
  const double norm = std::sqrt(grad.template cast<double>().squaredNorm());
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
