#include "core/config/schema.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/random/distribution.hpp"

namespace rlx {
namespace {

std::string range_text(const OptionInfo& o) {
  return fmt::format("[{}, {}]{}", o.lo, o.hi, o.unit.empty() ? "" : " " + o.unit);
}

double constant_or_throw(const std::string& text, const char* expected) {
  try {
    return parse_constant(trim(text));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) + "; expected " + expected);
  }
}

}  // namespace

double parse_number_text(const std::string& text, const OptionInfo& info) {
  const double v = constant_or_throw(text, "a number");
  if (!std::isfinite(v)) throw std::invalid_argument("not a finite number");
  if (!(v >= info.lo && v <= info.hi))
    throw std::invalid_argument("out of range; expected a value in " + range_text(info));
  return v;
}

long parse_integer_text(const std::string& text, const OptionInfo& info) {
  const double v = constant_or_throw(text, "a whole number");
  if (!std::isfinite(v) || v != std::floor(v))
    throw std::invalid_argument("not a whole number; expected a whole number in " +
                                range_text(info));
  if (!(v >= info.lo && v <= info.hi))
    throw std::invalid_argument("out of range; expected a whole number in " + range_text(info));
  return static_cast<long>(v);
}

bool parse_boolean_text(const std::string& text) {
  const std::string v = trim(text);
  if (v == "true" || v == "True" || v == "1") return true;
  if (v == "false" || v == "False" || v == "0") return false;
  throw std::invalid_argument("not a boolean; expected true or false");
}

std::string parse_choice_text(const std::string& text, const OptionInfo& info) {
  const std::string v = trim(text);
  for (const auto& c : info.choices)
    if (c == v) return v;
  std::string msg = "not a valid choice";
  const std::string near = nearest_name(v, info.choices);
  if (!near.empty()) msg += " (did you mean '" + near + "'?)";
  throw std::invalid_argument(msg + "; expected one of " + join_names(info.choices));
}

std::vector<std::string> list_items_text(const std::string& text, const std::string& example) {
  std::string v = trim(text);
  if (v.size() < 2 || v.front() != '[' || v.back() != ']')
    throw std::invalid_argument("not a list; expected e.g. " + example);
  v = v.substr(1, v.size() - 2);
  std::vector<std::string> out;
  if (trim(v).empty()) return out;
  std::size_t start = 0;
  while (true) {
    const auto comma = v.find(',', start);
    out.push_back(
        trim(v.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (out.back().empty()) throw std::invalid_argument("an empty item; expected e.g. " + example);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::vector<int> parse_int_list_text(const std::string& text, const OptionInfo& info) {
  std::vector<int> out;
  for (const std::string& item : list_items_text(text, "[64, 64]")) {
    const double d = constant_or_throw(item, "whole numbers");
    if (d != std::floor(d) || d < info.lo || d > info.hi)
      throw std::invalid_argument(
          fmt::format("{} is out of range; expected whole numbers in {}", item, range_text(info)));
    out.push_back(static_cast<int>(d));
  }
  return out;
}

std::string format_number(double v) { return fmt::format("{}", v); }

std::string format_int_list(const std::vector<int>& v) {
  return fmt::format("[{}]", fmt::join(v, ", "));
}

void check_option_values(const std::vector<OptionInfo>& options, const OptionValues& values,
                         const std::string& prefix, const std::string& owner) {
  std::vector<std::string> names;
  for (const auto& o : options) names.push_back(o.name);
  for (const auto& [name, text] : values) {
    const OptionInfo* info = nullptr;
    for (const auto& o : options)
      if (o.name == name) info = &o;
    if (!info)
      throw ConfigError(prefix + "." + name, unknown_name_message(owner + " option", name, names));
    try {
      switch (info->kind) {
        case OptionKind::number:
          parse_number_text(text, *info);
          break;
        case OptionKind::integer:
          parse_integer_text(text, *info);
          break;
        case OptionKind::boolean:
          parse_boolean_text(text);
          break;
        case OptionKind::choice:
          parse_choice_text(text, *info);
          break;
        case OptionKind::int_list:
          parse_int_list_text(text, *info);
          break;
        case OptionKind::text:
        case OptionKind::expression:
          if (trim(text).empty()) throw std::invalid_argument("empty; expected a value");
          break;
      }
    } catch (const std::invalid_argument& e) {
      throw ConfigError(prefix + "." + name, "'" + text + "': " + e.what());
    }
  }
}

OptionValues canonical_option_values(const std::vector<OptionInfo>& options,
                                     const OptionValues& values) {
  OptionValues out;
  for (const auto& [name, text] : values) {
    std::string v = trim(text);
    for (const auto& o : options) {
      if (o.name != name) continue;
      try {
        if (o.kind == OptionKind::number) v = format_number(parse_number_text(text, o));
        if (o.kind == OptionKind::integer) v = std::to_string(parse_integer_text(text, o));
        if (o.kind == OptionKind::boolean) v = parse_boolean_text(text) ? "true" : "false";
        if (o.kind == OptionKind::int_list) v = format_int_list(parse_int_list_text(text, o));
      } catch (const std::invalid_argument&) {
      }
    }
    out.emplace_back(name, v);
  }
  return out;
}

OptionValues resolve_option_values(const std::vector<OptionInfo>& options,
                                   const OptionValues& values, const std::string& prefix,
                                   const std::string& owner) {
  OptionValues out = values;
  for (const auto& o : options) {
    bool written = false;
    for (const auto& v : values) written = written || v.first == o.name;
    if (written) continue;
    if (o.required)
      throw ConfigError(prefix + "." + o.name,
                        "missing required parameter '" + o.name + "' of " + owner);
    out.emplace_back(o.name, o.default_value);
  }
  return out;
}

}  // namespace rlx
