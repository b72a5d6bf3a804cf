#include "core/expr/formula_tokens.hpp"

#include <cctype>

namespace rlx {
namespace {

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

}  // namespace

FormulaToken formula_token_at(const std::string& text, std::size_t i) {
  FormulaToken t;
  t.begin = i;
  std::size_t j = i;
  const auto c = static_cast<unsigned char>(text[i]);
  if (std::isalpha(c) || c == '_') {
    t.kind = FormulaToken::Kind::identifier;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_'))
      ++j;
  } else if (is_digit(text[i]) || text[i] == '.') {
    t.kind = FormulaToken::Kind::number;
    while (j < text.size() && (is_digit(text[j]) || text[j] == '.')) ++j;
    if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
      ++j;
      if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
      while (j < text.size() && is_digit(text[j])) ++j;
    }
  } else {
    j = i + 1;
  }
  t.end = j;
  return t;
}

}  // namespace rlx
