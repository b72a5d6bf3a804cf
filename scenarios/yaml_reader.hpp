#pragma once
// Private to scenarios/: typed, strict reading of a yaml-cpp tree. Every read records where
// the key was written and every failure throws ScenarioError in the one message format
//   FILE:LINE:COL: KEY: what is wrong (did you mean 'X'?); expected WHAT
// Keys set by --set overrides are located as "--set dotted.key" instead of file:line:col.
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "scenarios/scenario.hpp"

namespace rlx::scenario_detail {

// "a" + "b" -> "a.b"; "" + "b" -> "b".
std::string child_path(const std::string& parent, const std::string& key);
// "a.b" + 2 -> "a.b[2]".
std::string index_path(const std::string& parent, std::size_t i);
// "a, b, c", abbreviated past 24 names ("..., (N in all)"); used in "expected one of ..."
// lists.
std::string join_names(const std::vector<std::string>& names);
// A letter or '_', then letters, digits and '_': a name a formula can use.
bool is_identifier(const std::string& s);

// One key: value pair of a mapping, with its dotted path.
struct Entry {
  std::string key;
  std::string path;
  YAML::Node key_node;
  YAML::Node value;
};

class Reader {
 public:
  // `override_paths`: canonical dotted paths set by --set (their subtrees are "--set" located).
  Reader(std::string file, std::vector<std::string> override_paths,
         std::map<std::string, SourceLocation>& locations);

  // Where `node` (written at `path`) came from: "file:line:col" or "--set key".
  std::string locate(const YAML::Node& node, const std::string& path) const;
  SourceLocation location_of(const YAML::Node& node, const std::string& path) const;

  // Throws "LOC: PATH: what[; expected expected]".
  [[noreturn]] void fail(const YAML::Node& node, const std::string& path, const std::string& what,
                         const std::string& expected = "") const;
  // Unknown name `name` at `path`: "LOC: PATH: what 'name' (did you mean 'near'?); expected
  // one of CHOICES[alternatives]" (the suggestion as names.hpp words it).
  [[noreturn]] void fail_unknown(const YAML::Node& node, const std::string& path,
                                 const std::string& what, const std::string& name,
                                 const std::vector<std::string>& choices,
                                 const std::string& alternatives = "") const;

  void record(const YAML::Node& node, const std::string& path);

  // The entries of a mapping in the order written, each key checked against `allowed`
  // (unknown and duplicate keys throw). A null node (`key:` with nothing) is an empty map.
  std::vector<Entry> entries(const YAML::Node& map, const std::string& path,
                             const std::vector<std::string>& allowed);
  // Same, without a key check (keys are names the caller checks, e.g. state names).
  std::vector<Entry> named_entries(const YAML::Node& map, const std::string& path);
  // The elements of a sequence, recorded as path[i]. A null node is an empty list.
  std::vector<YAML::Node> elements(const YAML::Node& seq, const std::string& path);

  // Scalars. Numbers accept YAML numbers and constant expressions ("pi/2", "-2*pi").
  double number(const YAML::Node& n, const std::string& path) const;
  double number_in(const YAML::Node& n, const std::string& path, double lo, double hi,
                   bool lo_open = false) const;
  int integer(const YAML::Node& n, const std::string& path, int lo) const;
  bool boolean(const YAML::Node& n, const std::string& path) const;
  std::string text(const YAML::Node& n, const std::string& path) const;
  // Text checked for balanced parentheses (the usual sign of an unquoted comma in [ ] or { }).
  std::string formula(const YAML::Node& n, const std::string& path) const;
  std::vector<double> numbers(const YAML::Node& n, const std::string& path);

  void require_map(const YAML::Node& n, const std::string& path) const;

  const std::string& file() const { return file_; }

 private:
  std::string override_covering(const std::string& path) const;

  std::string file_;
  std::vector<std::string> overrides_;
  std::map<std::string, SourceLocation>& locations_;
};

// Bounds on what a scenario may make rlx read (a 16 MiB scenario is already absurd; the
// bounds keep /dev/zero or a generated file from filling memory).
inline constexpr std::size_t kMaxScenarioFileBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxFormulaChars = 4096;
inline constexpr std::size_t kMaxYamlNodes = 1000000;  // after expanding aliases
inline constexpr std::size_t kMaxYamlDepth = 64;
// Seeds of one train or sweep, settings of one grid, trials (settings x seeds) of one sweep,
// envs stepped in lockstep.
inline constexpr std::size_t kMaxSeeds = 10000;
inline constexpr std::size_t kMaxGridSettings = 10000;
inline constexpr std::size_t kMaxSweepTrials = 100000;
inline constexpr int kMaxEnvs = 4096;

// A file's text; ScenarioError "cannot open 'PATH': reason" when it cannot be read, is larger
// than kMaxScenarioFileBytes or holds NUL bytes (binary).
std::string read_text_file(const std::string& path);
// YAML text -> tree; ScenarioError "NAME:LINE:COL: invalid YAML: ..." on a syntax error, and
// for a tree past kMaxYamlNodes nodes or kMaxYamlDepth levels.
YAML::Node parse_yaml(const std::string& text, const std::string& name);

// The entry for `key` among a mapping's entries, or nullptr.
const Entry* find_entry(const std::vector<Entry>& es, const std::string& key);
bool contains(const std::vector<std::string>& names, const std::string& name);

// The kind of a node in words ("a mapping", "a list", "the text 'abc'"), for messages.
std::string describe(const YAML::Node& n);

}  // namespace rlx::scenario_detail
