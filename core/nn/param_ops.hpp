#pragma once
// Operations on flat parameter / gradient vectors shared by the learners. Plain overloads
// for float and double (rather than templates) so that calls like
// clip_grad_norm(net.grad(), 0.5) or polyak_update(target, source, 0.005) need no template
// argument.
#include <initializer_list>
#include <type_traits>

#include "core/nn/mlp.hpp"
#include "core/nn/types.hpp"

namespace rlx::nn {

// torch.nn.utils.clip_grad_norm_: the global L2 norm over every given gradient; when it
// exceeds max_norm all are scaled by max_norm / (norm + 1e-6). Returns the norm BEFORE
// clipping (what SB3 and CleanRL log). max_norm must be positive. The squared norm is summed
// in double, over 32 partial sums added in a fixed order (param_ops.cpp).
float clip_grad_norm(VectorRef<float> grad, float max_norm);
double clip_grad_norm(VectorRef<double> grad, double max_norm);
// Several vectors clipped together (e.g. separate actor and critic networks that PyTorch
// would hold in one module): clip_grad_norm({&actor.grad(), &critic.grad()}, 0.5f).
float clip_grad_norm(std::initializer_list<Vector<float>*> grads, float max_norm);
double clip_grad_norm(std::initializer_list<Vector<double>*> grads, double max_norm);

// Polyak averaging of target networks (SB3 polyak_update; DDPG/TD3/SAC):
//   target = (1 - tau) target + tau source,   tau in [0, 1]; tau = 1 copies.
void polyak_update(VectorRef<float> target, const ConstVectorRef<float>& source, float tau);
void polyak_update(VectorRef<double> target, const ConstVectorRef<double>& source, double tau);
// The same on networks, whose sizes must match.
template <typename Scalar>
void polyak_update(Mlp<Scalar>& target, const Mlp<Scalar>& source,
                   std::type_identity_t<Scalar> tau);

extern template void polyak_update<float>(Mlp<float>&, const Mlp<float>&, float);
extern template void polyak_update<double>(Mlp<double>&, const Mlp<double>&, double);

}  // namespace rlx::nn
