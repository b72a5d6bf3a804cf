#pragma once
// Formulas written in a scenario (observations, termination, reward `expr` terms), parsed
// once by muParser and evaluated many times against a VarTable.
//
// Available beyond muParser's built-ins (sin, cos, tan, exp, log, sqrt, abs, sign, min, max,
// ternary `c ? a : b`, comparison and logical operators):
//   pi                  constant
//   wrap(a)             angle folded into (-pi, pi]
//   clip(v, lo, hi)     v limited to [lo, hi]
//   sq(v)               v * v
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/config/names.hpp"  // nearest_name, for the callers of this header
#include "core/expr/var_table.hpp"

namespace mu {
class Parser;
}

namespace rlx {

// Error in a formula: the message names the formula, the position and, for an unknown
// name, the nearest variable that exists.
class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Named values fixed when a formula is parsed (a plant's parameters): muParser folds them
// into the bytecode, so `g*m*a*sin(theta)` costs one multiplication per evaluation.
using Constants = std::vector<std::pair<std::string, double>>;

class Expression {
 public:
  Expression(const std::string& text, VarTable& vars, const Constants& constants = {});
  ~Expression();
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;

  double eval() const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::unique_ptr<mu::Parser> parser_;
};

// Several formulas evaluated in one pass (muParser's comma-separated multiple results).
class ExpressionList {
 public:
  ExpressionList();
  ExpressionList(const std::vector<std::string>& texts, VarTable& vars,
                 const Constants& constants = {});
  ~ExpressionList();
  ExpressionList(ExpressionList&&) noexcept;
  ExpressionList& operator=(ExpressionList&&) noexcept;

  int size() const { return n_; }
  void eval(double* out) const;

 private:
  int n_ = 0;
  std::unique_ptr<mu::Parser> parser_;
};

// Names that appear in `text` as identifiers (used to report unknown variables early).
std::vector<std::string> identifiers_in(const std::string& text);

}  // namespace rlx
