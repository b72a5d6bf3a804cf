#pragma once
// Weight initialisers with Keras' definitions (keras/initializers), fan_in and fan_out taken
// per dense layer (fan_in = inputs, fan_out = outputs); biases are zero except for kDefault.
//   uniform         U(-0.05, 0.05)                       (RandomUniform defaults)
//   normal          N(0, 0.05^2)                         (RandomNormal defaults)
//   zero            0
//   lecun_uniform   U(-l, l), l = sqrt(3 / fan_in)
//   glorot_uniform  U(-l, l), l = sqrt(6 / (fan_in + fan_out))
//   he_uniform      U(-l, l), l = sqrt(6 / fan_in)
//   glorot_normal   truncated normal, std sqrt(2 / (fan_in + fan_out))
//   he_normal       truncated normal, std sqrt(2 / fan_in)
//   default         PyTorch nn.Linear.reset_parameters: kaiming_uniform(a = sqrt(5)), i.e.
//                   W ~ U(-1/sqrt(fan_in), 1/sqrt(fan_in)) and b from the same bound, which
//                   is what Stable-Baselines3 users get.
// The truncated normals follow Keras' VarianceScaling: draw from N(0, s^2) with
// s = std / .87962566103423978 and redraw anything beyond 2 s, so the result has the nominal std.
// All draws come from the caller's rlx::Rng, weights in column-major (out x in) order, then biases.
#include <string>
#include <string_view>

#include "core/nn/types.hpp"
#include "core/random/rng.hpp"

namespace rlx::nn {

enum class Init {
  kDefault,
  kGlorotNormal,
  kGlorotUniform,
  kHeNormal,
  kHeUniform,
  kLecunUniform,
  kNormal,
  kUniform,
  kZero,
};

// Keras' constant: the std of a standard normal truncated to [-2, 2].
inline constexpr double kTruncatedNormalStd = .87962566103423978;

// "default", "glorot_normal", "glorot_uniform", "he_normal", "he_uniform", "lecun_uniform",
// "normal", "uniform", "zero"; an unknown name throws std::invalid_argument listing them.
Init init_from_name(std::string_view name);
std::string to_string(Init init);
std::string init_names();

// A standard normal truncated to [-2, 2] by rejection (Keras TruncatedNormal).
double truncated_standard_normal(Rng& rng);

// Fills one dense layer: W is (fan_out x fan_in), b has fan_out entries.
template <typename Scalar>
void init_dense(Init init, MatrixRef<Scalar> weight, VectorRef<Scalar> bias, Rng& rng);

}  // namespace rlx::nn
