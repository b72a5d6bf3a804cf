// The `reward:` section: a tree of term nodes, `sum: [...]` / `product: [...]` shorthands,
// each node's parameters checked against the options of its term where they were written.
#include "scenarios/reward_reader.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/config/schema.hpp"
#include "core/config_error.hpp"

namespace rlx::scenario_detail {
namespace {

const RewardSpec& read_reward_spec(Reader& r, const YAML::Node& n, const std::string& path,
                                   const std::string& name) {
  std::vector<std::string> names;
  for (const auto& s : reward_registry()) {
    if (s.name == name) return s;
    names.push_back(s.name);
  }
  r.fail_unknown(n, path, "unknown reward term", name, names);
}

// The text of parameter `o` as written at `e`, checked against `o` (type, range, choices).
// Numbers are kept as written ("pi/2"); a value that is no number at all gets the loader's
// usual wording.
std::string read_param(Reader& r, const Entry& e, const OptionInfo& o, const RewardSpec& spec,
                       const std::string& path) {
  std::string text;
  if (o.kind == OptionKind::expression) {
    text = r.formula(e.value, e.path);
  } else {
    if (o.kind == OptionKind::number || o.kind == OptionKind::integer) r.number(e.value, e.path);
    text = r.text(e.value, e.path);
  }
  try {
    check_option_values(spec.params, {{e.key, text}}, path, reward_owner(spec.name));
  } catch (const ConfigError& err) {
    r.fail(e.value, e.path, err.what());
  }
  return text;
}

// `values` followed by every parameter not written, at its default; a missing required one
// is reported at the node, with what it expects.
OptionValues resolve_params(Reader& r, const YAML::Node& n, const std::string& path,
                            const RewardSpec& spec, const OptionValues& values) {
  try {
    return resolve_option_values(spec.params, values, path, reward_owner(spec.name));
  } catch (const ConfigError& err) {
    for (const auto& o : spec.params)
      if (child_path(path, o.name) == err.key())
        r.fail(n, path, err.what(), o.name + ": " + (o.doc.empty() ? "a value" : o.doc));
    r.fail(n, path, err.what());
  }
}

void read_children(Reader& r, const YAML::Node& n, const std::string& path, const RewardSpec& spec,
                   const Entry* children, const Entry* weights, RewardConfig& cfg) {
  const std::string terms_path = child_path(path, "terms");
  if (children) {
    const auto items = r.elements(children->value, terms_path);
    for (std::size_t i = 0; i < items.size(); ++i)
      cfg.terms.push_back(read_reward(r, items[i], index_path(terms_path, i)));
  }
  if (cfg.terms.empty())
    r.fail(children ? children->value : n, children ? terms_path : path,
           "combinator '" + spec.name + "' has no terms", "terms: a list of reward nodes");
  if (weights) {
    cfg.weights = r.numbers(weights->value, weights->path);
    if (cfg.weights.size() != cfg.terms.size())
      r.fail(weights->value, weights->path,
             fmt::format("{} weights for {} terms", cfg.weights.size(), cfg.terms.size()),
             "one weight per term (or no weights: all 1)");
  }
}

}  // namespace

RewardConfig read_reward(Reader& r, const YAML::Node& n, const std::string& path) {
  r.require_map(n, path);
  const auto es = r.named_entries(n, path);
  const Entry* term = find_entry(es, "term");
  const Entry* shorthand = nullptr;
  for (const char* c : {"sum", "product"})
    if (!term && !shorthand) shorthand = find_entry(es, c);
  if (!term && !shorthand) {
    std::vector<std::string> names;
    for (const auto& s : reward_registry()) names.push_back(s.name);
    r.fail(n, path, "missing required key 'term'",
           "term: one of " + join_names(names) + " (or the shorthand sum: [...] / product: [...])");
  }

  RewardConfig cfg;
  const std::string name = term ? r.text(term->value, term->path) : shorthand->key;
  const RewardSpec& spec = term ? read_reward_spec(r, term->value, term->path, name)
                                : read_reward_spec(r, shorthand->key_node, shorthand->path, name);
  cfg.term = spec.name;

  std::vector<std::string> allowed;
  if (term) {
    allowed.push_back("term");
    for (const auto& o : spec.params) allowed.push_back(o.name);
    if (spec.combinator) allowed.insert(allowed.end(), {"terms", "weights"});
  } else {
    allowed = {shorthand->key, "weights"};
  }
  const Entry* children = nullptr;
  const Entry* weights = nullptr;
  for (const auto& e : es) {
    if (!contains(allowed, e.key)) {
      if ((e.key == "terms" || e.key == "weights") && !spec.combinator)
        r.fail(e.key_node, e.path,
               "reward term '" + spec.name + "' is not a combinator and takes no '" + e.key + "'",
               "one of " + join_names(allowed) + "; combine terms with sum or product");
      r.fail_unknown(e.key_node, e.path,
                     term ? "unknown " + spec.name + " parameter" : "unknown key", e.key, allowed);
    }
    if (e.key == "term") continue;
    if (e.key == "terms" || (shorthand && e.key == shorthand->key)) {
      children = &e;
    } else if (e.key == "weights") {
      weights = &e;
    } else {
      const auto& o = *std::find_if(spec.params.begin(), spec.params.end(),
                                    [&](const OptionInfo& q) { return q.name == e.key; });
      cfg.values.emplace_back(e.key, read_param(r, e, o, spec, path));
    }
  }
  // Defaults follow the written values, so the resolved config lists every parameter.
  cfg.values = resolve_params(r, n, path, spec, cfg.values);
  if (spec.combinator) read_children(r, n, path, spec, children, weights, cfg);
  return cfg;
}

}  // namespace rlx::scenario_detail
