#include "scenarios/yaml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/config/names.hpp"
#include "core/random/distribution.hpp"

namespace rlx::scenario_detail {
namespace {

bool starts_below(const std::string& path, const std::string& prefix) {
  if (path.size() <= prefix.size() || path.compare(0, prefix.size(), prefix) != 0) return false;
  const char c = path[prefix.size()];
  return c == '.' || c == '[';
}

bool parens_balanced(const std::string& s) {
  int depth = 0;
  for (char c : s) {
    if (c == '(') ++depth;
    if (c == ')' && --depth < 0) return false;
  }
  return depth == 0;
}

// Lists of valid names are printed in full up to this many; longer ones are abbreviated.
constexpr std::size_t kMaxListed = 24;

}  // namespace

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index_path(const std::string& parent, std::size_t i) {
  return fmt::format("{}[{}]", parent, i);
}

std::string join_names(const std::vector<std::string>& names) {
  if (names.size() <= kMaxListed) return rlx::join_names(names);
  const std::vector<std::string> head(names.begin(), names.begin() + kMaxListed);
  return fmt::format("{}, ... ({} in all)", rlx::join_names(head), names.size());
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::string read_text_file(const std::string& path) {
  // A directory opens as a stream on Linux and reads as nothing (or fails mid-read).
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ScenarioError("'" + path + "' is a directory; expected a YAML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError("cannot open '" + path + "': " + std::strerror(errno));
  // Read at most one byte past the limit, so /dev/zero or a runaway file cannot fill memory.
  std::string text;
  char buf[65536];
  while (in && text.size() <= kMaxScenarioFileBytes) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<std::size_t>(in.gcount()));
  }
  if (text.size() > kMaxScenarioFileBytes)
    throw ScenarioError(fmt::format(
        "'{}' is larger than {} MiB; expected a scenario or grid file (YAML text) of at most "
        "that size",
        path, kMaxScenarioFileBytes >> 20));
  if (text.find('\0') != std::string::npos)
    throw ScenarioError("'" + path + "' holds NUL bytes: a binary file, not YAML text");
  return text;
}

namespace {

// Walks the tree as the readers will (aliases expanded), failing past kMaxYamlNodes nodes
// (an alias bomb: a few lines that expand to billions) or kMaxYamlDepth levels.
void check_tree_size(const YAML::Node& n, const std::string& name, std::size_t depth,
                     std::size_t& visited) {
  if (++visited > kMaxYamlNodes)
    throw ScenarioError(fmt::format(
        "{}: expands to more than {} YAML nodes (aliases repeating aliases?); expected a "
        "scenario of a reasonable size",
        name, kMaxYamlNodes));
  if (depth > kMaxYamlDepth) {
    const auto& m = n.Mark();
    throw ScenarioError(fmt::format("{}:{}:{}: nested deeper than {} levels; expected a scenario",
                                    name, std::max(0, m.line) + 1, std::max(0, m.column) + 1,
                                    kMaxYamlDepth));
  }
  if (n.IsMap())
    for (auto it = n.begin(); it != n.end(); ++it) {
      check_tree_size(it->first, name, depth + 1, visited);
      check_tree_size(it->second, name, depth + 1, visited);
    }
  else if (n.IsSequence())
    for (auto it = n.begin(); it != n.end(); ++it) check_tree_size(*it, name, depth + 1, visited);
}

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(fmt::format("{}:{}:{}: invalid YAML: {}; expected well-formed YAML", name,
                                    std::max(0, e.mark.line) + 1, std::max(0, e.mark.column) + 1,
                                    e.msg));
  } catch (const YAML::Exception& e) {
    throw ScenarioError(
        fmt::format("{}: invalid YAML: {}; expected well-formed YAML", name, e.what()));
  }
  std::size_t visited = 0;
  check_tree_size(root, name, 0, visited);
  return root;
}

const Entry* find_entry(const std::vector<Entry>& es, const std::string& key) {
  for (const auto& e : es)
    if (e.key == key) return &e;
  return nullptr;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "empty";
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  return "'" + n.Scalar() + "'";
}

Reader::Reader(std::string file, std::vector<std::string> override_paths,
               std::map<std::string, SourceLocation>& locations)
    : file_(std::move(file)), overrides_(std::move(override_paths)), locations_(locations) {}

std::string Reader::override_covering(const std::string& path) const {
  std::string best;
  for (const auto& o : overrides_)
    if ((path == o || starts_below(path, o)) && o.size() >= best.size()) best = o;
  return best;
}

SourceLocation Reader::location_of(const YAML::Node& node, const std::string& path) const {
  if (const std::string o = override_covering(path); !o.empty()) return {"--set " + o, 0, 0};
  if (node.IsDefined() && !node.Mark().is_null())
    return {file_, node.Mark().line + 1, node.Mark().column + 1};
  // A map the override created on its way down (e.g. `plant.params` for --set plant.params.m).
  for (const auto& o : overrides_)
    if (starts_below(o, path)) return {"--set " + o, 0, 0};
  return {file_, 0, 0};
}

std::string Reader::locate(const YAML::Node& node, const std::string& path) const {
  const SourceLocation l = location_of(node, path);
  if (l.line <= 0) return l.file;
  return fmt::format("{}:{}:{}", l.file, l.line, l.column);
}

void Reader::fail(const YAML::Node& node, const std::string& path, const std::string& what,
                  const std::string& expected) const {
  std::string msg = locate(node, path) + ": ";
  if (!path.empty()) msg += path + ": ";
  msg += what;
  if (!expected.empty()) msg += "; expected " + expected;
  throw ScenarioError(msg);
}

void Reader::fail_unknown(const YAML::Node& node, const std::string& path, const std::string& what,
                          const std::string& name, const std::vector<std::string>& choices,
                          const std::string& alternatives) const {
  const std::string expected =
      choices.empty() ? "" : "one of " + join_names(choices) + alternatives;
  fail(node, path, what + " '" + name + "'" + did_you_mean(name, choices), expected);
}

void Reader::record(const YAML::Node& node, const std::string& path) {
  locations_[path] = location_of(node, path);
}

void Reader::require_map(const YAML::Node& n, const std::string& path) const {
  if (!n.IsMap()) fail(n, path, "is " + describe(n), "a mapping of key: value");
}

std::vector<Entry> Reader::named_entries(const YAML::Node& map, const std::string& path) {
  std::vector<Entry> out;
  if (!map.IsDefined() || map.IsNull()) return out;
  require_map(map, path);
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar())
      fail(it->first, path, "a key is " + describe(it->first), "plain names as keys");
    Entry e{it->first.Scalar(), child_path(path, it->first.Scalar()), it->first, it->second};
    if (!seen.insert(e.key).second)
      fail(e.key_node, e.path, "duplicate key '" + e.key + "'", "each key once");
    record(e.key_node, e.path);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<Entry> Reader::entries(const YAML::Node& map, const std::string& path,
                                   const std::vector<std::string>& allowed) {
  std::vector<Entry> out = named_entries(map, path);
  for (const auto& e : out)
    if (std::find(allowed.begin(), allowed.end(), e.key) == allowed.end())
      fail_unknown(e.key_node, e.path, "unknown key", e.key, allowed);
  return out;
}

std::vector<YAML::Node> Reader::elements(const YAML::Node& seq, const std::string& path) {
  std::vector<YAML::Node> out;
  if (!seq.IsDefined() || seq.IsNull()) return out;
  if (!seq.IsSequence()) fail(seq, path, "is " + describe(seq), "a list [a, b, ...]");
  for (std::size_t i = 0; i < seq.size(); ++i) {
    record(seq[i], index_path(path, i));
    out.push_back(seq[i]);
  }
  return out;
}

std::string Reader::text(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) fail(n, path, "is " + describe(n), "a single value (text)");
  return n.Scalar();
}

std::string Reader::formula(const YAML::Node& n, const std::string& path) const {
  const std::string t = rlx::trim(text(n, path));
  if (t.empty()) fail(n, path, "is empty", "a formula");
  if (t.size() > kMaxFormulaChars)
    fail(n, path, fmt::format("is a formula of {} characters", t.size()),
         fmt::format("at most {} (define: names parts of a long formula)", kMaxFormulaChars));
  if (!parens_balanced(t))
    fail(n, path, "'" + t + "' has unbalanced parentheses",
         "a complete formula (inside [ ] or { } a comma ends a value, so quote values that "
         "contain commas: \"uniform(-1, 1)\")");
  // muParser reads "a, b" as two results; one entry must be one value, never a shifted column.
  int depth = 0;
  for (char c : t) {
    depth += c == '(' ? 1 : c == ')' ? -1 : 0;
    if (c == ',' && depth == 0)
      fail(n, path, "'" + t + "' is more than one formula (a comma outside parentheses)",
           "one formula per entry: write each value as an entry of its own, e.g. "
           "[cos(theta), sin(theta)]");
  }
  return t;
}

double Reader::number(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) fail(n, path, "is " + describe(n), "a number (or a constant such as pi/2)");
  const std::string t = rlx::trim(n.Scalar());
  // Plain decimals go through from_chars, which rounds correctly, so values written back by
  // scenario_to_yaml re-load bit for bit; anything else is a constant expression.
  double v = 0.0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  if (res.ec == std::errc() && res.ptr == t.data() + t.size()) {
    if (!std::isfinite(v)) fail(n, path, "'" + t + "' is not finite", "a finite number");
    return v;
  }
  try {
    return parse_constant(t);
  } catch (const std::invalid_argument&) {
    fail(n, path, "'" + t + "' is not a number", "a number (or a constant such as pi/2)");
  }
}

double Reader::number_in(const YAML::Node& n, const std::string& path, double lo, double hi,
                         bool lo_open) const {
  const double v = number(n, path);
  const bool ok = (lo_open ? v > lo : v >= lo) && v <= hi;
  if (!ok) {
    std::string expected;
    if (std::isinf(hi))
      expected = fmt::format("a number {} {}", lo_open ? ">" : ">=", lo);
    else if (std::isinf(lo))
      expected = fmt::format("a number <= {}", hi);
    else
      expected = fmt::format("a number in {}{}, {}]", lo_open ? "(" : "[", lo, hi);
    fail(n, path, fmt::format("{} is out of range", v), expected);
  }
  return v;
}

int Reader::integer(const YAML::Node& n, const std::string& path, int lo) const {
  const double v = number(n, path);
  const std::string expected = fmt::format("a whole number >= {}", lo);
  if (v != std::floor(v)) fail(n, path, fmt::format("{} is not a whole number", v), expected);
  if (v < lo || v > INT_MAX) fail(n, path, fmt::format("{} is out of range", v), expected);
  return static_cast<int>(v);
}

bool Reader::boolean(const YAML::Node& n, const std::string& path) const {
  if (n.IsScalar()) {
    const std::string t = rlx::trim(n.Scalar());
    if (t == "true" || t == "True" || t == "TRUE") return true;
    if (t == "false" || t == "False" || t == "FALSE") return false;
  }
  fail(n, path, "is " + describe(n), "true or false");
}

std::vector<double> Reader::numbers(const YAML::Node& n, const std::string& path) {
  std::vector<double> out;
  const auto items = elements(n, path);
  for (std::size_t i = 0; i < items.size(); ++i)
    out.push_back(number(items[i], index_path(path, i)));
  return out;
}

}  // namespace rlx::scenario_detail
