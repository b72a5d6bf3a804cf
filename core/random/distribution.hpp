#pragma once
// Distribution strings used in `env.init` and `env.goals`:
//   3.5 | -pi/2 | uniform(a, b) | normal(mu, sigma) | choice(v1, v2, ...)
// Arguments are constant expressions (numbers, pi, + - * /).
#include <string>
#include <vector>

#include "core/random/rng.hpp"

namespace rlx {

struct Distribution {
  enum class Kind { constant, uniform, normal, choice };
  Kind kind = Kind::constant;
  std::vector<double>
      args;          // constant: {v}; uniform: {lo, hi}; normal: {mu, sigma}; choice: values
  std::string text;  // as written, for error messages and config write-back

  double sample(Rng& rng) const;
  double mean() const;  // the nominal value (used by `rlx simulate` goals and LQR set points)

  bool operator==(const Distribution&) const = default;
};

// Throws std::invalid_argument with a message that says what was expected.
Distribution parse_distribution(const std::string& text);

// Evaluates a constant arithmetic expression such as "-pi/4" or "2*pi" (no variables).
double parse_constant(const std::string& text);

}  // namespace rlx
