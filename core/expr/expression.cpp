#include "core/expr/expression.hpp"

#include <muParser.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/expr/formula_tokens.hpp"

namespace rlx {
namespace {

double wrap_angle(double a) {
  // Folds into (-pi, pi]; remainder keeps it exact for already-folded values.
  double r = std::remainder(a, 2.0 * M_PI);
  if (r <= -M_PI) r += 2.0 * M_PI;
  return r;
}
double clip3(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }
double square(double v) { return v * v; }

bool is_constant(const std::string& name, const Constants& constants) {
  return std::any_of(constants.begin(), constants.end(),
                     [&](const auto& c) { return c.first == name; });
}

std::unique_ptr<mu::Parser> make_parser(const std::string& text, VarTable& vars,
                                        const Constants& constants) {
  auto p = std::make_unique<mu::Parser>();
  p->DefineConst("pi", M_PI);
  const std::vector<std::string> ids = identifiers_in(text);
  for (const auto& [name, value] : constants)
    if (vars.find(name) < 0 && std::find(ids.begin(), ids.end(), name) != ids.end())
      p->DefineConst(name, value);
  p->DefineFun("wrap", wrap_angle);
  p->DefineFun("clip", clip3);
  p->DefineFun("sq", square);
  for (const auto& name : ids) {
    const int slot = vars.find(name);
    if (slot >= 0) p->DefineVar(name, vars.address(slot));
  }
  try {
    p->SetExpr(text);
    // Evaluating once compiles to bytecode and surfaces unknown names and syntax errors here,
    // not in the first env step.
    int n = 0;
    p->Eval(n);
  } catch (const mu::Parser::exception_type& e) {
    std::string msg = "in formula '" + text + "': " + e.GetMsg();
    const std::string token = e.GetToken();
    if (!token.empty() && vars.find(token) < 0 && !is_constant(token, constants) &&
        std::isalpha(static_cast<unsigned char>(token[0]))) {
      std::vector<std::string> known = vars.names();
      for (const auto& c : constants) known.push_back(c.first);
      const std::string near = nearest_name(token, known);
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      msg += "; known names: ";
      for (std::size_t i = 0; i < known.size(); ++i) msg += (i ? ", " : "") + known[i];
    }
    throw ExpressionError(msg);
  }
  return p;
}

}  // namespace

std::vector<std::string> identifiers_in(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < text.size();) {
    const FormulaToken t = formula_token_at(text, i);
    if (t.kind == FormulaToken::Kind::identifier) {
      std::string id = text.substr(t.begin, t.end - t.begin);
      if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
    }
    i = t.end;
  }
  return out;
}

Expression::Expression(const std::string& text, VarTable& vars, const Constants& constants)
    : text_(text), parser_(make_parser(text, vars, constants)) {}
Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;
double Expression::eval() const { return parser_->Eval(); }

ExpressionList::ExpressionList(const std::vector<std::string>& texts, VarTable& vars,
                               const Constants& constants)
    : n_(static_cast<int>(texts.size())) {
  if (texts.empty()) return;
  std::string joined;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    // Each formula on its own first, so an error names the one at fault.
    Expression single(texts[i], vars, constants);
    joined += (i ? ", " : "") + texts[i];
  }
  parser_ = make_parser(joined, vars, constants);
}
ExpressionList::ExpressionList() = default;
ExpressionList::~ExpressionList() = default;
ExpressionList::ExpressionList(ExpressionList&&) noexcept = default;
ExpressionList& ExpressionList::operator=(ExpressionList&&) noexcept = default;

void ExpressionList::eval(double* out) const {
  if (n_ == 0) return;
  int n = 0;
  const double* v = parser_->Eval(n);
  for (int i = 0; i < n_; ++i) out[i] = v[i];
}

}  // namespace rlx
