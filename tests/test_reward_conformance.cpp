// One conformance test for every entry of reward_registry(): a loop, so a new term is covered
// without a new test. Each term builds from its defaults and evaluates finite, its options
// round-trip through its schema, and bad values are refused with the key and a suggestion.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "core/config/schema.hpp"
#include "core/config_error.hpp"
#include "core/expr/expression.hpp"
#include "core/expr/var_table.hpp"
#include "core/random/rng.hpp"
#include "rewards/registry.hpp"

using rlx::ConfigError;
using rlx::OptionInfo;
using rlx::OptionKind;
using rlx::OptionValues;
using rlx::RewardConfig;
using rlx::RewardSpec;
using rlx::VarTable;

namespace {

// The key under which every node is built: errors must name "<kNode>.<param>".
const std::string kNode = "reward.terms[0]";

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// Identifiers of `text` that are variables: not "pi", not a function call such as sqrt(.).
std::vector<std::string> variables_in(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& id : rlx::identifiers_in(text)) {
    if (id == "pi" || std::regex_search(text, std::regex("\\b" + id + "\\s*\\("))) continue;
    out.push_back(id);
  }
  return out;
}

// The node for `spec` with its defaults: a value "x" for each required formula, and for a
// combinator two children.
RewardConfig default_node(const RewardSpec& spec) {
  RewardConfig c;
  c.term = spec.name;
  for (const auto& p : spec.params)
    if (p.required) c.values.emplace_back(p.name, "x");
  if (spec.combinator) {
    RewardConfig child;
    child.term = "expr";
    child.values = {{"formula", "x"}};
    c.terms = {child, child};
  }
  return c;
}

// Every variable the node's default formulas name (and "x"), each with its prev_ twin.
VarTable table_for(const RewardSpec& spec) {
  std::vector<std::string> names = {"x"};
  for (const auto& p : spec.params)
    if (p.kind == OptionKind::expression)
      for (const auto& id : variables_in(p.default_value))
        if (std::find(names.begin(), names.end(), id) == names.end()) names.push_back(id);
  VarTable v;
  for (const auto& n : names) v.add(n);
  for (const auto& n : names) v.add("prev_" + n);
  return v;
}

// The ConfigError building `cfg` throws; fails the test when none is thrown.
ConfigError build_error(const RewardConfig& cfg, VarTable& vars) {
  try {
    rlx::build_reward(cfg, vars, kNode);
  } catch (const ConfigError& e) {
    return e;
  }
  FAIL("expected a ConfigError for term '" << cfg.term << "'");
  return ConfigError("", "");
}

// `values` with `name` set to `text` (replacing a value already there).
OptionValues with(OptionValues values, const std::string& name, const std::string& text) {
  std::erase_if(values, [&](const auto& v) { return v.first == name; });
  values.emplace_back(name, text);
  return values;
}

// Values of `p` that are valid, as the schema writes them (so they read back the same).
std::vector<std::string> valid_values(const OptionInfo& p) {
  const bool lo = std::isfinite(p.lo), hi = std::isfinite(p.hi);
  switch (p.kind) {
    case OptionKind::number:
      if (lo && hi) return {rlx::format_number(p.lo), rlx::format_number((p.lo + p.hi) / 2)};
      if (lo) return {rlx::format_number(std::max(p.lo, 0.0) + 0.75)};
      if (hi) return {rlx::format_number(p.hi - 0.75)};
      return {"-0.375", "2.5"};
    case OptionKind::integer:
      return {std::to_string(static_cast<long>(lo ? p.lo : -3)),
              std::to_string(static_cast<long>(hi ? p.hi : 7))};
    case OptionKind::boolean:
      return {"true", "false"};
    case OptionKind::choice:
      return p.choices;
    case OptionKind::expression:
      return {"x + 1"};
    case OptionKind::text:
      return {"some_text"};
    case OptionKind::int_list:
      return {"[1, 2]"};
  }
  return {};
}

// Values of `p` outside its range (empty when it has none).
std::vector<std::string> out_of_range_values(const OptionInfo& p) {
  std::vector<std::string> out;
  if (p.kind != OptionKind::number && p.kind != OptionKind::integer) return out;
  if (std::isfinite(p.lo)) {
    out.push_back(rlx::format_number(p.lo - std::max(1.0, std::fabs(p.lo))));
    if (p.lo > 0) out.push_back("0");  // the bound of a "> 0" option
  }
  if (std::isfinite(p.hi)) out.push_back(rlx::format_number(p.hi + std::max(1.0, std::fabs(p.hi))));
  return out;
}

}  // namespace

TEST_CASE("reward registry is sorted by name, each entry complete", "[unit][rewards]") {
  const auto& reg = rlx::reward_registry();
  REQUIRE(!reg.empty());
  for (std::size_t i = 1; i < reg.size(); ++i) CHECK(reg[i - 1].name < reg[i].name);
  for (const auto& spec : reg) {
    INFO(spec.name);
    CHECK(spec.make != nullptr);
    CHECK(spec.resolve != nullptr);
    for (const auto& p : spec.params) {
      INFO(p.name);
      CHECK(!p.doc.empty());
      CHECK(p.required == p.default_value.empty());
      if (p.kind == OptionKind::choice) CHECK(!p.choices.empty());
    }
  }
}

TEST_CASE("every reward term built with its defaults evaluates finite", "[unit][rewards]") {
  rlx::Rng rng(20240611);
  for (const auto& spec : rlx::reward_registry()) {
    INFO(spec.name);
    VarTable vars = table_for(spec);
    const auto term = rlx::build_reward(default_node(spec), vars, kNode);
    for (int k = 0; k < 8; ++k) {
      for (int i = 0; i < vars.size(); ++i) vars[i] = rng.uniform(-2.0, 2.0);
      const double r = term->evaluate();
      INFO("sample " << k);
      CHECK(std::isfinite(r));
    }
  }
}

TEST_CASE("every reward parameter round-trips through its schema", "[unit][rewards]") {
  for (const auto& spec : rlx::reward_registry()) {
    INFO(spec.name);
    const OptionValues base = default_node(spec).values;
    // Defaults alone: every option, in schema order, at describe()'s default.
    const OptionValues resolved = spec.resolve(base, kNode);
    REQUIRE(resolved.size() == spec.params.size());
    for (std::size_t i = 0; i < resolved.size(); ++i) {
      CHECK(resolved[i].first == spec.params[i].name);
      if (!spec.params[i].required) CHECK(resolved[i].second == spec.params[i].default_value);
    }
    CHECK_NOTHROW(rlx::check_option_values(spec.params, resolved, kNode, "test"));
    // Each option at each of a few valid values: write -> read -> write is identical.
    for (const auto& p : spec.params) {
      for (const auto& value : valid_values(p)) {
        INFO(p.name << " = " << value);
        const OptionValues once = spec.resolve(with(base, p.name, value), kNode);
        CHECK(spec.resolve(once, kNode) == once);
        for (const auto& [name, text] : once)
          if (name == p.name) CHECK(text == value);
      }
    }
  }
}

TEST_CASE("reward terms reject unknown, out-of-range and unlisted values", "[unit][rewards]") {
  int ranges_checked = 0, choices_checked = 0;
  for (const auto& spec : rlx::reward_registry()) {
    INFO(spec.name);
    VarTable vars = table_for(spec);
    const RewardConfig base = default_node(spec);

    {  // unknown parameter: key and did-you-mean
      std::string longest;
      for (const auto& p : spec.params)
        if (p.name.size() > longest.size()) longest = p.name;
      RewardConfig bad = base;
      const std::string typo = longest.empty() ? "scale" : longest.substr(0, longest.size() - 1);
      bad.values.emplace_back(typo, "1");
      const ConfigError e = build_error(bad, vars);
      CHECK(e.key() == kNode + "." + typo);
      CHECK(contains(e.what(), "unknown"));
      if (!longest.empty()) CHECK(contains(e.what(), "did you mean '" + longest + "'"));
    }
    {  // out-of-range numbers and choices outside `choices`
      for (const auto& p : spec.params) {
        std::vector<std::string> bad_values = out_of_range_values(p);
        ranges_checked += static_cast<int>(bad_values.size());
        if (p.kind == OptionKind::choice) {
          bad_values.push_back("no_such_choice");
          ++choices_checked;
        }
        for (const auto& value : bad_values) {
          INFO(p.name << " = " << value);
          RewardConfig bad = base;
          bad.values = with(base.values, p.name, value);
          CHECK(build_error(bad, vars).key() == kNode + "." + p.name);
          // The loader's check, without building, refuses it under the same key.
          CHECK_THROWS_AS(rlx::check_option_values(spec.params, {{p.name, value}}, kNode, "t"),
                          ConfigError);
        }
      }
    }
  }
  // The registry has both kinds of constraint, so the loops above tested something.
  CHECK(ranges_checked > 0);
  CHECK(choices_checked > 0);
}
