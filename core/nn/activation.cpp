#include "core/nn/activation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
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

namespace {

// alpha * expm1(v) where v <= 0 (or NaN), v elsewhere; then times `scale`: the ELU (scale 1)
// and SELU of every entry, in place.
//
// Why not std::expm1 per entry: glibc's expm1f is a scalar call of about 20 ns (Eigen does not
// vectorise expm1), and an Eigen select() evaluates both branches, so the selu layers' expm1
// was 70 % of an a2c_meur run, five times the layers' matrix products. Floats are done 16 at
// a time on the stack (no allocation) with vectorised float arithmetic:
//   |v| < 0.35: the Taylor series of expm1 to v^8 (truncation below 1e-9 relative), by Horner;
//   otherwise: Eigen's vectorised exp(v) - 1 (|expm1| > 0.29 there, so the subtraction
//   loses under one bit).
// Both are within 2 ulp of expm1(v) (tests/test_nn.cpp checks it against the double expm1);
// NaN stays NaN and -inf gives -alpha. The instruction set is fixed at compile time and
// nothing is threaded, so one binary always gives the same bits.
template <typename Scalar>
void elu_in_place(MatrixRef<Scalar> y, Scalar alpha, Scalar scale) {
  for (Eigen::Index j = 0; j < y.cols(); ++j) {
    Scalar* col = y.col(j).data();
    for (Eigen::Index i = 0; i < y.rows(); ++i) {
      const Scalar v = col[i];
      col[i] = scale * (v > Scalar(0) ? v : alpha * std::expm1(v));
    }
  }
}

template <>
void elu_in_place<float>(MatrixRef<float> y, float alpha, float scale) {
  constexpr Eigen::Index kChunk = 16;
  using Chunk = Eigen::Array<float, kChunk, 1>;
  for (Eigen::Index j = 0; j < y.cols(); ++j) {
    float* col = y.col(j).data();
    const Eigen::Index rows = y.rows();
    for (Eigen::Index i0 = 0; i0 < rows; i0 += kChunk) {
      const Eigen::Index n = std::min(kChunk, rows - i0);
      Chunk v = Chunk::Zero();
      v.head(n) = Eigen::Map<const Eigen::ArrayXf>(col + i0, n);
      // Horner: v (1 + v/2 (1 + v/3 (1 + ... (1 + v/8)))).
      Chunk series = Chunk::Constant(1.0f);
      for (int k = 8; k >= 2; --k) series = 1.0f + v * (1.0f / static_cast<float>(k)) * series;
      series *= v;
      // Its own statement: Eigen 3.4 evaluates a select() one scalar at a time, so an exp()
      // inside one would be glibc's scalar expf.
      const Chunk e = v.exp() - 1.0f;
      for (Eigen::Index k = 0; k < n; ++k) {
        const float x = v(k);
        const float em1 = std::fabs(x) < 0.35f ? series(k) : e(k);
        col[i0 + k] = scale * (x > 0.0f ? x : alpha * em1);
      }
    }
  }
}

}  // namespace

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
      // expm1, as tf.nn.elu, for accuracy near 0.
      elu_in_place<Scalar>(y, Scalar(kEluAlpha), Scalar(1));
      return;
    case Activation::kSelu:
      elu_in_place<Scalar>(y, Scalar(kSeluAlpha), Scalar(kSeluScale));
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
