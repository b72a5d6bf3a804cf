#include "scenarios/yaml_diff.hpp"

#include <yaml-cpp/yaml.h>

#include <set>

namespace rlx {
namespace {

YAML::Node parse_or_scalar(const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception&) {
    return YAML::Node(text);
  }
}

std::string shown(const YAML::Node& n) {
  if (!n.IsDefined()) return "(absent)";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  std::string s = e.c_str();
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

std::string join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::optional<YamlDifference> differ(const YAML::Node& a, const YAML::Node& b,
                                     const std::string& path) {
  if (a.IsDefined() && b.IsDefined() && a.Type() == b.Type()) {
    if (a.IsMap()) {
      std::vector<std::string> keys;
      std::set<std::string> seen;
      for (const YAML::Node* m : {&a, &b})
        for (auto it = m->begin(); it != m->end(); ++it) {
          const std::string k = it->first.IsScalar() ? it->first.Scalar() : shown(it->first);
          if (seen.insert(k).second) keys.push_back(k);
        }
      for (const auto& k : keys)
        if (auto d = differ(a[k], b[k], join(path, k))) return d;
      return std::nullopt;
    }
    if (a.IsSequence()) {
      const std::size_t n = std::max(a.size(), b.size());
      for (std::size_t i = 0; i < n; ++i) {
        const std::string p = path + "[" + std::to_string(i) + "]";
        if (i >= a.size() || i >= b.size())
          return YamlDifference{p, i < a.size() ? shown(a[i]) : "(absent)",
                                i < b.size() ? shown(b[i]) : "(absent)"};
        if (auto d = differ(a[i], b[i], p)) return d;
      }
      return std::nullopt;
    }
    if (!a.IsScalar() || a.Scalar() == b.Scalar()) return std::nullopt;
  }
  if (!a.IsDefined() && !b.IsDefined()) return std::nullopt;
  return YamlDifference{path.empty() ? "(the whole scenario)" : path, shown(a), shown(b)};
}

}  // namespace

std::optional<YamlDifference> first_yaml_difference(const std::string& a, const std::string& b) {
  return differ(parse_or_scalar(a), parse_or_scalar(b), "");
}

}  // namespace rlx
