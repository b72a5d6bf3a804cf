#include "rewards/term_support.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "core/random/distribution.hpp"

namespace rlx::reward_detail {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool is_identifier(const std::string& s) {
  if (s.empty()) return false;
  const auto first = static_cast<unsigned char>(s[0]);
  if (!std::isalpha(first) && s[0] != '_') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return out;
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
  // Same tokenisation as identifiers_in, but the text between tokens is kept verbatim.
  std::string out;
  int count = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t j = i;
    if (std::isalpha(c) || c == '_') {
      while (j < text.size() &&
             (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_'))
        ++j;
      const std::string id = text.substr(i, j - i);
      if (vars.find("prev_" + id) >= 0) {
        out += "prev_" + id;
        ++count;
      } else {
        out += id;
      }
    } else if (std::isdigit(c) || c == '.') {
      while (j < text.size() &&
             (std::isdigit(static_cast<unsigned char>(text[j])) || text[j] == '.'))
        ++j;
      if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
        ++j;
        if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
        while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
      }
      out.append(text, i, j - i);
    } else {
      j = i + 1;
      out += text[i];
    }
    i = j;
  }
  if (renamed) *renamed = count;
  return out;
}

Params::Params(const RewardConfig& cfg, const RewardSpec& spec, const std::string& key)
    : cfg_(cfg), spec_(spec), key_(key) {
  std::vector<std::string> valid;
  for (const auto& p : spec.params) valid.push_back(p.name);
  for (const auto& [name, value] : cfg.values) {
    (void)value;
    if (std::any_of(valid.begin(), valid.end(), [&](const std::string& v) { return v == name; }))
      continue;
    std::string msg = "reward term '" + spec.name + "' has no parameter '" + name + "'";
    const std::string near = nearest_name(name, valid);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    msg += valid.empty() ? "; it takes no parameters" : "; its parameters: " + join(valid);
    throw ConfigError(key + "." + name, msg);
  }
  if (!spec.combinator && !cfg.terms.empty())
    throw ConfigError(key + ".terms", "reward term '" + spec.name +
                                          "' takes no child terms (only sum and product do)");
  if (!spec.combinator && !cfg.weights.empty())
    throw ConfigError(key + ".weights",
                      "reward term '" + spec.name + "' takes no weights (only sum does)");
}

const RewardParam& Params::spec_param(const std::string& name) const {
  for (const auto& p : spec_.params)
    if (p.name == name) return p;
  throw std::logic_error("reward term '" + spec_.name + "' reads undeclared parameter '" + name +
                         "'");
}

ConfigError Params::error(const std::string& name, const std::string& message) const {
  return ConfigError(key_ + "." + name,
                     "reward term '" + spec_.name + "', parameter '" + name + "': " + message);
}

const std::string& Params::text(const std::string& name) const {
  const RewardParam& p = spec_param(name);
  for (const auto& [n, v] : cfg_.values)
    if (n == name) return v;
  if (p.default_value.empty()) throw error(name, "is required (" + p.doc + ")");
  return p.default_value;
}

double Params::number(const std::string& name) const {
  try {
    return parse_constant(text(name));
  } catch (const std::invalid_argument& e) {
    throw error(name, std::string("expected a number: ") + e.what());
  }
}

double Params::positive(const std::string& name) const {
  const double v = number(name);
  if (!(v > 0.0)) throw error(name, "must be > 0, got '" + text(name) + "'");
  return v;
}

double Params::non_negative(const std::string& name) const {
  const double v = number(name);
  if (!(v >= 0.0)) throw error(name, "must be >= 0, got '" + text(name) + "'");
  return v;
}

bool Params::flag(const std::string& name) const {
  const double v = number(name);
  if (v != 0.0 && v != 1.0) throw error(name, "must be 0 or 1, got '" + text(name) + "'");
  return v == 1.0;
}

std::string Params::choice(const std::string& name, const std::vector<std::string>& choices) const {
  const std::string v = trim(text(name));
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  std::string msg = "'" + v + "' is not one of " + join(choices);
  const std::string near = nearest_name(v, choices);
  if (!near.empty()) msg += " (did you mean '" + near + "'?)";
  throw error(name, msg);
}

Formula Params::formula(const std::string& name, VarTable& vars) const {
  try {
    return Formula(text(name), vars);
  } catch (const ExpressionError& e) {
    throw error(name, e.what());
  }
}

Formula Params::prev_formula(const std::string& name, VarTable& vars) const {
  const std::string& t = text(name);
  int renamed = 0;
  const std::string prev = rename_to_prev(t, vars, &renamed);
  if (renamed == 0)
    throw error(name, "formula '" + t +
                          "' names no state or defined variable that has a prev_ value, so its "
                          "previous-step value would always equal its current one");
  try {
    return Formula(prev, vars);
  } catch (const ExpressionError& e) {
    throw error(name, e.what());
  }
}

}  // namespace rlx::reward_detail
