#include "core/random/distribution.hpp"

#include <muParser.h>

#include <cmath>
#include <stdexcept>

#include "core/config/names.hpp"

namespace rlx {
namespace {

// Splits "a, b, c" at top-level commas (commas inside parentheses stay).
std::vector<std::string> split_args(const std::string& s) {
  std::vector<std::string> out;
  int depth = 0;
  std::string cur;
  for (char c : s) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

}  // namespace

double parse_constant(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) throw std::invalid_argument("empty value");
  try {
    mu::Parser p;
    p.DefineConst("pi", M_PI);
    p.SetExpr(t);
    const double v = p.Eval();
    if (!std::isfinite(v)) throw std::invalid_argument("'" + t + "' is not finite");
    return v;
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument("'" + t + "' is not a constant expression (" + e.GetMsg() + ")");
  }
}

Distribution parse_distribution(const std::string& text) {
  Distribution d;
  d.text = trim(text);
  const auto open = d.text.find('(');
  const std::string head = open == std::string::npos ? "" : trim(d.text.substr(0, open));
  const bool is_call = open != std::string::npos && d.text.back() == ')' &&
                       (head == "uniform" || head == "normal" || head == "choice");
  if (!is_call) {
    d.kind = Distribution::Kind::constant;
    try {
      d.args = {parse_constant(d.text)};
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string(e.what()) +
                                  "; expected a number, uniform(a, b), normal(mu, sigma) or "
                                  "choice(v1, v2, ...)");
    }
    return d;
  }
  const std::string inner = d.text.substr(open + 1, d.text.size() - open - 2);
  for (const auto& a : split_args(inner)) d.args.push_back(parse_constant(a));
  if (head == "uniform") {
    d.kind = Distribution::Kind::uniform;
    if (d.args.size() != 2 || !(d.args[0] <= d.args[1]))
      throw std::invalid_argument("uniform(a, b) needs two arguments with a <= b, got '" + d.text +
                                  "'");
  } else if (head == "normal") {
    d.kind = Distribution::Kind::normal;
    if (d.args.size() != 2 || !(d.args[1] >= 0))
      throw std::invalid_argument("normal(mu, sigma) needs two arguments with sigma >= 0, got '" +
                                  d.text + "'");
  } else {
    d.kind = Distribution::Kind::choice;
    if (d.args.empty()) throw std::invalid_argument("choice(...) needs at least one value");
  }
  return d;
}

double Distribution::sample(Rng& rng) const {
  switch (kind) {
    case Kind::constant:
      return args[0];
    case Kind::uniform:
      return rng.uniform(args[0], args[1]);
    case Kind::normal:
      return rng.normal(args[0], args[1]);
    case Kind::choice:
      return args[rng.uniform_index(args.size())];
  }
  return 0.0;
}

double Distribution::mean() const {
  switch (kind) {
    case Kind::constant:
      return args[0];
    case Kind::uniform:
      return 0.5 * (args[0] + args[1]);
    case Kind::normal:
      return args[0];
    case Kind::choice:
      return args[0];  // the first listed value is the nominal one
  }
  return 0.0;
}

}  // namespace rlx
