#include "core/nn/activation.hpp"

#include <array>
#include <stdexcept>
#include <utility>

namespace rlx::nn {
namespace {

// Sorted by name (docs/architecture.md, principle 4: explicit sorted lists).
constexpr std::array<std::pair<std::string_view, Activation>, 6> kActivations{{
    {"elu", Activation::kElu},
    {"linear", Activation::kLinear},
    {"relu", Activation::kRelu},
    {"selu", Activation::kSelu},
    {"sigmoid", Activation::kSigmoid},
    {"tanh", Activation::kTanh},
}};

}  // namespace

Activation activation_from_name(std::string_view name) {
  for (const auto& [n, a] : kActivations)
    if (n == name) return a;
  throw std::invalid_argument("unknown activation '" + std::string(name) +
                              "'; valid: " + activation_names());
}

std::string to_string(Activation a) {
  for (const auto& [n, act] : kActivations)
    if (act == a) return std::string(n);
  return "unknown";
}

std::string activation_names() {
  std::string out;
  for (const auto& [n, a] : kActivations) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

template <typename Scalar>
void apply_activation(Activation a, MatrixRef<Scalar> y) {
  auto arr = y.array();
  switch (a) {
    case Activation::kLinear:
      return;
    case Activation::kRelu:
      arr = arr.max(Scalar(0));
      return;
    case Activation::kElu:
      // expm1 as tf.nn.elu does, for accuracy near 0. select() evaluates both branches,
      // but an overflowing expm1 of a large positive x is never selected.
      arr = (arr > Scalar(0)).select(arr, Scalar(kEluAlpha) * arr.expm1());
      return;
    case Activation::kSelu:
      arr = Scalar(kSeluScale) * (arr > Scalar(0)).select(arr, Scalar(kSeluAlpha) * arr.expm1());
      return;
    case Activation::kTanh:
      arr = arr.tanh();
      return;
    case Activation::kSigmoid:
      arr = arr.logistic();
      return;
  }
}

template <typename Scalar>
void multiply_by_derivative(Activation a, ConstMatrixRef<Scalar> y, MatrixRef<Scalar> g) {
  const auto ya = y.array();
  auto ga = g.array();
  switch (a) {
    case Activation::kLinear:
      return;
    case Activation::kRelu:
      ga = (ya > Scalar(0)).select(ga, Scalar(0));
      return;
    case Activation::kElu:
      // x <= 0: y = alpha (e^x - 1), so f'(x) = alpha e^x = y + alpha.
      ga *= (ya > Scalar(0)).select(Scalar(1), ya + Scalar(kEluAlpha));
      return;
    case Activation::kSelu:
      // x <= 0: y = scale alpha (e^x - 1), so f'(x) = y + scale alpha.
      ga *= (ya > Scalar(0)).select(Scalar(kSeluScale), ya + Scalar(kSeluScale * kSeluAlpha));
      return;
    case Activation::kTanh:
      ga *= Scalar(1) - ya.square();
      return;
    case Activation::kSigmoid:
      ga *= ya * (Scalar(1) - ya);
      return;
  }
}

template void apply_activation<float>(Activation, MatrixRef<float>);
template void apply_activation<double>(Activation, MatrixRef<double>);
template void multiply_by_derivative<float>(Activation, ConstMatrixRef<float>, MatrixRef<float>);
template void multiply_by_derivative<double>(Activation, ConstMatrixRef<double>, MatrixRef<double>);

}  // namespace rlx::nn
