#pragma once
// The tokens of a formula's text as rlx's own scans see them (the names it reads, the prev_
// renaming of reward terms): identifiers [A-Za-z_][A-Za-z0-9_]*, numbers with an optional
// exponent (so the 'e' of 1e-3 is no name), and single other characters. muParser parses
// the formula itself; this only has to agree with it on what a name is.
#include <cstddef>
#include <string>

namespace rlx {

struct FormulaToken {
  enum class Kind { identifier, number, other };
  Kind kind = Kind::other;
  std::size_t begin = 0, end = 0;  // text[begin, end), end > begin
};

// The token that starts at text[i] (i < text.size()).
FormulaToken formula_token_at(const std::string& text, std::size_t i);

}  // namespace rlx
