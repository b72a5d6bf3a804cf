#pragma once
// Element-wise activations with Keras' definitions (keras/activations.py):
//   relu(x) = max(x, 0); elu(x) = x if x > 0 else alpha (e^x - 1), alpha = 1;
//   selu(x) = scale * elu(x, alpha) with Klambauer et al.'s constants (below);
//   tanh; sigmoid(x) = 1 / (1 + e^-x); linear(x) = x.
// Every derivative is written as a function of the activation's OUTPUT y, so a training
// tape keeps only post-activation values and activations are applied in place.
#include <string>
#include <string_view>

#include "core/nn/types.hpp"

namespace rlx::nn {

enum class Activation { kLinear, kRelu, kElu, kSelu, kTanh, kSigmoid };

// Keras' selu constants (Klambauer et al. 2017, "Self-Normalizing Neural Networks").
inline constexpr double kSeluAlpha = 1.6732632423543772848170429916717;
inline constexpr double kSeluScale = 1.0507009873554804934193349852946;
inline constexpr double kEluAlpha = 1.0;

// "linear", "relu", "elu", "selu", "tanh", "sigmoid"; an unknown name throws
// std::invalid_argument listing the valid ones.
Activation activation_from_name(std::string_view name);
std::string to_string(Activation a);
// The valid names, sorted, comma separated (for error messages and `rlx list`).
std::string activation_names();

// y = f(y), in place.
template <typename Scalar>
void apply_activation(Activation a, MatrixRef<Scalar> y);

// g = g * f'(x), where y = f(x) is the stored output (g is dL/dy on entry, dL/dx on exit).
// At the kink of relu, elu and selu (x = 0) the left-hand derivative is used, as PyTorch
// does for relu (relu'(0) = 0).
template <typename Scalar>
void multiply_by_derivative(Activation a, ConstMatrixRef<Scalar> y, MatrixRef<Scalar> g);

}  // namespace rlx::nn
