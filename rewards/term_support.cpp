#include "rewards/term_support.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "core/config/names.hpp"
#include "core/expr/formula_tokens.hpp"
#include "core/random/distribution.hpp"

namespace rlx::reward_detail {
namespace {

bool is_identifier(const std::string& s) {
  if (s.empty()) return false;
  const auto first = static_cast<unsigned char>(s[0]);
  if (!std::isalpha(first) && s[0] != '_') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

}  // namespace

Formula::Formula(const std::string& text, VarTable& vars) : text_(trim(text)) {
  if (is_identifier(text_)) {
    const int slot = vars.find(text_);
    if (slot >= 0) {
      slot_ = vars.address(slot);
      return;
    }
  }
  const auto ids = identifiers_in(text_);
  const bool constant = std::all_of(ids.begin(), ids.end(), [&](const std::string& id) {
    return id == "pi" && vars.find("pi") < 0;
  });
  if (constant) {
    try {
      constant_ = parse_constant(text_);
      return;
    } catch (const std::invalid_argument&) {
      // Not plain arithmetic (or a syntax error): let the full parser say what is wrong.
    }
  }
  expr_.emplace(text_, vars);
}

std::string rename_to_prev(const std::string& text, const VarTable& vars, int* renamed) {
  // identifiers_in's tokens (core/expr/formula_tokens.hpp), the text between names verbatim.
  std::string out;
  int count = 0;
  for (std::size_t i = 0; i < text.size();) {
    const FormulaToken t = formula_token_at(text, i);
    const std::string token = text.substr(t.begin, t.end - t.begin);
    if (t.kind == FormulaToken::Kind::identifier && vars.find("prev_" + token) >= 0) {
      out += "prev_" + token;
      ++count;
    } else {
      out += token;
    }
    i = t.end;
  }
  if (renamed) *renamed = count;
  return out;
}

ConfigError param_error(const std::string& key, const std::string& param,
                        const std::string& message) {
  return ConfigError(key + "." + param, "parameter '" + param + "': " + message);
}

Formula compile_formula(const std::string& text, VarTable& vars, const std::string& key,
                        const std::string& param) {
  try {
    return Formula(text, vars);
  } catch (const ExpressionError& e) {
    throw param_error(key, param, e.what());
  }
}

Formula compile_prev_formula(const std::string& text, VarTable& vars, const std::string& key,
                             const std::string& param) {
  int renamed = 0;
  const std::string prev = rename_to_prev(text, vars, &renamed);
  if (renamed == 0)
    throw param_error(key, param,
                      "formula '" + text +
                          "' names no state or defined variable that has a prev_ value, so its "
                          "previous-step value would always equal its current one");
  return compile_formula(prev, vars, key, param);
}

}  // namespace rlx::reward_detail
