#include "scenarios/yaml_overrides.hpp"

#include <fmt/format.h>

#include "core/config/names.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/yaml_reader.hpp"

namespace rlx::scenario_detail {
namespace {

struct Segment {
  std::string key;  // a mapping key, or "" for an index
  std::size_t index = 0;
  bool is_index = false;
};

constexpr std::size_t kMaxOverrideIndex = 1000000;

[[noreturn]] void bad(const std::string& key, const std::string& what,
                      const std::string& expected = "") {
  std::string msg = "--set " + key + ": " + what;
  if (!expected.empty()) msg += "; expected " + expected;
  throw ScenarioError(msg);
}

// "reward.terms[0].scale" -> {reward} {terms} {[0]} {scale}.
std::vector<Segment> parse_path(const std::string& key) {
  const std::string expected = "a dotted key such as plant.dt or reward.terms[0].scale";
  std::vector<Segment> out;
  std::size_t i = 0;
  while (i <= key.size()) {
    std::size_t j = i;
    while (j < key.size() && key[j] != '.' && key[j] != '[' && key[j] != ']') ++j;
    if (j == i) bad(key, "empty key name in '" + key + "'", expected);
    out.push_back({key.substr(i, j - i)});
    while (j < key.size() && key[j] == '[') {
      const std::size_t close = key.find(']', j);
      const std::string digits = close == std::string::npos ? "" : key.substr(j + 1, close - j - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        bad(key, "bad list index in '" + key + "'", "[i] with a whole number i >= 0");
      // No scenario list is anywhere near this long; the bound also keeps stoul in range.
      if (digits.size() > 6)
        bad(key, "list index [" + digits + "] in '" + key + "' is too large",
            "an index below " + std::to_string(kMaxOverrideIndex));
      Segment s;
      s.is_index = true;
      s.index = std::stoul(digits);
      out.push_back(s);
      j = close + 1;
    }
    if (j == key.size()) break;
    if (key[j] != '.')
      bad(key, "unexpected '" + std::string(1, key[j]) + "' in '" + key + "'", expected);
    i = j + 1;
  }
  return out;
}

std::string canonical(const std::vector<Segment>& segs, std::size_t n) {
  std::string p;
  for (std::size_t i = 0; i < n; ++i)
    p = segs[i].is_index ? index_path(p, segs[i].index) : child_path(p, segs[i].key);
  return p;
}

void assign(YAML::Node node, const std::vector<Segment>& segs, std::size_t i,
            const YAML::Node& value, const std::string& key) {
  const Segment& s = segs[i];
  std::string here = canonical(segs, i);  // the node we are in
  if (here.empty()) here = "the scenario document";
  const bool last = i + 1 == segs.size();
  if (s.is_index) {
    if (!node.IsSequence())
      bad(key, fmt::format("'{}' is {}, not a list, so [{}] cannot index it", here, describe(node),
                           s.index));
    if (s.index >= node.size())
      bad(key,
          fmt::format("index [{}] is out of range: '{}' has {} elements", s.index, here,
                      node.size()),
          fmt::format("an index below {}", node.size()));
    if (last) {
      node[s.index] = value;
    } else {
      assign(node[s.index], segs, i + 1, value, key);
    }
    return;
  }
  if (node.IsScalar())
    bad(key, "cannot descend into '" + here + "', which holds the value '" + node.Scalar() + "'",
        "a path through mappings and lists");
  if (node.IsSequence()) bad(key, "'" + here + "' is a list; index it as " + here + "[i]");
  // `reward: {product: [...]}` is shorthand for {term: product, terms: [...]}; the loader
  // reports its children as reward.terms[i], so an override may address them that way too.
  std::string name = s.key;
  const YAML::Node& view = node;  // const lookups never insert keys
  if (name == "terms" && view.IsMap() && !view["terms"]) {
    if (view["sum"]) name = "sum";
    if (view["product"]) name = "product";
  }
  if (last) {
    node[name] = value;
  } else {
    assign(node[name], segs, i + 1, value, key);
  }
}

// --set plant.params.m=2 on a plant written in the scenario (type: ode): the value of the
// parameter it declares, keeping the long form's unit, doc and range; a name it does not
// declare is an error, as for the registry's plants. True when it handled the override.
bool assign_ode_param(YAML::Node root, const std::vector<Segment>& segs, const YAML::Node& value,
                      const std::string& key) {
  if (segs.size() != 3 || segs[0].is_index || segs[1].is_index || segs[2].is_index) return false;
  if (segs[0].key != "plant" || segs[1].key != "params" || !root.IsMap()) return false;
  const YAML::Node& view = root;
  const YAML::Node plant = view["plant"];
  if (!plant.IsMap() || !plant["type"] || !plant["type"].IsScalar() ||
      plant["type"].Scalar() != "ode")
    return false;
  YAML::Node params = root["plant"]["params"];
  std::vector<std::string> names;
  if (params.IsMap())
    for (auto it = params.begin(); it != params.end(); ++it) names.push_back(it->first.Scalar());
  if (!contains(names, segs[2].key))
    bad(key,
        "the ode plant declares no parameter '" + segs[2].key + "'" +
            did_you_mean(segs[2].key, names),
        names.empty() ? "a parameter declared under plant.params" : "one of " + join_names(names));
  YAML::Node param = params[segs[2].key];
  if (param.IsMap() && value.IsScalar()) {
    param["value"] = value;
  } else {
    params[segs[2].key] = value;
  }
  return true;
}

}  // namespace

std::vector<std::string> apply_overrides(YAML::Node root,
                                         const std::vector<std::string>& overrides) {
  std::vector<std::string> paths;
  for (const auto& ov : overrides) {
    const auto eq = ov.find('=');
    if (eq == std::string::npos)
      throw ScenarioError("--set " + ov +
                          ": no '=' in the override; expected KEY=VALUE, e.g. "
                          "plant.dt=0.01");
    std::string key = ov.substr(0, eq);
    while (!key.empty() && key.back() == ' ') key.pop_back();
    while (!key.empty() && key.front() == ' ') key.erase(key.begin());
    const std::vector<Segment> segs = parse_path(key);
    if (segs.front().is_index) bad(key, "a key must come before an index");
    YAML::Node value;
    try {
      value = YAML::Load(ov.substr(eq + 1));
    } catch (const YAML::ParserException& e) {
      bad(key, "value '" + ov.substr(eq + 1) + "' is not valid YAML (" + e.msg + ")",
          "a YAML value: 0.01, text, [1, 2] or {a: 1}");
    }
    if (assign_ode_param(root, segs, value, key)) {
      paths.push_back(canonical(segs, segs.size()));
      continue;
    }
    assign(root, segs, 0, value, key);
    paths.push_back(canonical(segs, segs.size()));
  }
  return paths;
}

}  // namespace rlx::scenario_detail
