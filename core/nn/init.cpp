#include "core/nn/init.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rlx::nn {
namespace {

constexpr std::array<std::pair<std::string_view, Init>, 9> kInits{{
    {"default", Init::kDefault},
    {"glorot_normal", Init::kGlorotNormal},
    {"glorot_uniform", Init::kGlorotUniform},
    {"he_normal", Init::kHeNormal},
    {"he_uniform", Init::kHeUniform},
    {"lecun_uniform", Init::kLecunUniform},
    {"normal", Init::kNormal},
    {"uniform", Init::kUniform},
    {"zero", Init::kZero},
}};

template <typename Scalar>
void fill_uniform(MatrixRef<Scalar> w, double limit, Rng& rng) {
  for (Eigen::Index j = 0; j < w.cols(); ++j)
    for (Eigen::Index i = 0; i < w.rows(); ++i)
      w(i, j) = static_cast<Scalar>(rng.uniform(-limit, limit));
}

template <typename Scalar>
void fill_normal(MatrixRef<Scalar> w, double stddev, Rng& rng) {
  for (Eigen::Index j = 0; j < w.cols(); ++j)
    for (Eigen::Index i = 0; i < w.rows(); ++i)
      w(i, j) = static_cast<Scalar>(rng.normal(0, stddev));
}

template <typename Scalar>
void fill_truncated_normal(MatrixRef<Scalar> w, double stddev, Rng& rng) {
  const double s = stddev / kTruncatedNormalStd;
  for (Eigen::Index j = 0; j < w.cols(); ++j)
    for (Eigen::Index i = 0; i < w.rows(); ++i)
      w(i, j) = static_cast<Scalar>(s * truncated_standard_normal(rng));
}

}  // namespace

Init init_from_name(std::string_view name) {
  for (const auto& [n, i] : kInits)
    if (n == name) return i;
  throw std::invalid_argument("unknown initialiser '" + std::string(name) +
                              "'; valid: " + init_names());
}

std::string to_string(Init init) {
  for (const auto& [n, i] : kInits)
    if (i == init) return std::string(n);
  return "unknown";
}

std::string init_names() {
  std::string out;
  for (const auto& [n, i] : kInits) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

double truncated_standard_normal(Rng& rng) {
  for (;;) {
    const double z = rng.normal();
    if (std::abs(z) <= 2.0) return z;
  }
}

template <typename Scalar>
void init_dense(Init init, MatrixRef<Scalar> weight, VectorRef<Scalar> bias, Rng& rng) {
  if (bias.size() != weight.rows())
    throw std::invalid_argument("init_dense: bias has " + std::to_string(bias.size()) +
                                " entries, weight has " + std::to_string(weight.rows()) + " rows");
  const double fan_in = static_cast<double>(weight.cols());
  const double fan_out = static_cast<double>(weight.rows());
  bias.setZero();
  switch (init) {
    case Init::kDefault: {
      // torch.nn.Linear: kaiming_uniform_(a=sqrt(5)) gives gain sqrt(2/(1+5)) and bound
      // gain * sqrt(3/fan_in) = 1/sqrt(fan_in); the bias uses 1/sqrt(fan_in) too.
      const double bound = 1.0 / std::sqrt(fan_in);
      fill_uniform<Scalar>(weight, bound, rng);
      for (Eigen::Index i = 0; i < bias.size(); ++i)
        bias(i) = static_cast<Scalar>(rng.uniform(-bound, bound));
      return;
    }
    case Init::kGlorotNormal:
      return fill_truncated_normal<Scalar>(weight, std::sqrt(2.0 / (fan_in + fan_out)), rng);
    case Init::kGlorotUniform:
      return fill_uniform<Scalar>(weight, std::sqrt(6.0 / (fan_in + fan_out)), rng);
    case Init::kHeNormal:
      return fill_truncated_normal<Scalar>(weight, std::sqrt(2.0 / fan_in), rng);
    case Init::kHeUniform:
      return fill_uniform<Scalar>(weight, std::sqrt(6.0 / fan_in), rng);
    case Init::kLecunUniform:
      return fill_uniform<Scalar>(weight, std::sqrt(3.0 / fan_in), rng);
    case Init::kNormal:
      return fill_normal<Scalar>(weight, 0.05, rng);
    case Init::kUniform:
      return fill_uniform<Scalar>(weight, 0.05, rng);
    case Init::kZero:
      weight.setZero();
      return;
  }
}

template void init_dense<float>(Init, MatrixRef<float>, VectorRef<float>, Rng&);
template void init_dense<double>(Init, MatrixRef<double>, VectorRef<double>, Rng&);

}  // namespace rlx::nn
