// The `learner:` and `train:` sections: the learner type and its options (kept as text, checked
// against the learner's options where written), the budget, seeds and evaluation schedule.
#include "scenarios/learner_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/config/schema.hpp"
#include "core/config_error.hpp"
#include "scenarios/section_keys.hpp"

namespace rlx::scenario_detail {

namespace {

// A scalar as written, or a flow list "[a, b]" of scalars: hyperparameters travel as text
// and each learner reads them typed (learners/registry.hpp).
std::string hyper_text(Reader& r, const Entry& e) {
  if (e.value.IsSequence()) {
    std::string out = "[";
    const auto items = r.elements(e.value, e.path);
    for (std::size_t i = 0; i < items.size(); ++i)
      out += (i ? ", " : "") + r.text(items[i], index_path(e.path, i));
    return out + "]";
  }
  return r.text(e.value, e.path);
}

}  // namespace

void read_learner(Reader& r, const Entry& section, LearnerConfig& lc) {
  r.require_map(section.value, section.path);
  const auto es = r.named_entries(section.value, section.path);
  const Entry* type = find_entry(es, "type");
  if (!type)
    r.fail(section.value, section.path, "missing required key 'type'", "type: sac, ppo, ...");
  lc.type = r.text(type->value, type->path);
  std::vector<std::string> names;
  for (const auto& s : learner_registry()) names.push_back(s.name);
  if (!contains(names, lc.type))
    r.fail_unknown(type->value, type->path, "unknown learner", lc.type, names);
  const LearnerSpec& spec = find_learner(lc.type);
  std::vector<std::string> params;
  for (const auto& p : spec.params) params.push_back(p.name);
  lc.values.clear();
  for (const auto& e : es) {
    if (e.key == "type") continue;
    if (!contains(params, e.key))
      r.fail_unknown(e.key_node, e.path, "unknown " + lc.type + " hyperparameter", e.key, params);
    lc.values.emplace_back(e.key, hyper_text(r, e));
  }
  try {
    validate_learner_config(lc);
  } catch (const ConfigError& err) {
    for (const auto& e : es)
      if ("learner." + e.key == err.key()) r.fail(e.value, e.path, err.what());
    r.fail(section.value, section.path, err.what());
  }
  // Resolved config: every hyperparameter listed, defaults after the written ones.
  for (const auto& p : spec.params) {
    bool written = false;
    for (const auto& [k, v] : lc.values) written = written || k == p.name;
    if (!written) lc.values.emplace_back(p.name, p.default_value);
  }
}

namespace {

// A step or episode count: a whole number in [lo, 1e12]; 1.5 is refused, never truncated.
long read_count(Reader& r, const Entry& e, double lo) {
  const double v = r.number_in(e.value, e.path, lo, 1e12);
  if (v != std::floor(v))
    r.fail(e.value, e.path, fmt::format("{} is not a whole number", v),
           fmt::format("a whole number in [{}, 1e12]", lo));
  return static_cast<long>(v);
}

// stop_when: {metric: mean_return, at_least: 350}
void read_stop_rule(Reader& r, const Entry& e, StopRule& rule) {
  static const std::vector<std::string> kMetrics = {"mean_return", "success_rate",
                                                    "train_mean_return"};
  const auto es = r.entries(e.value, e.path, {"metric", "at_least", "window"});
  if (const Entry* w = find_entry(es, "window")) rule.window = r.integer(w->value, w->path, 1);
  const Entry* metric = find_entry(es, "metric");
  const Entry* at_least = find_entry(es, "at_least");
  if (!at_least)
    r.fail(e.value, e.path, "missing required key 'at_least'",
           "stop_when: {metric: mean_return, at_least: 350}");
  rule.metric = "mean_return";
  if (metric) {
    rule.metric = r.text(metric->value, metric->path);
    if (!contains(kMetrics, rule.metric))
      r.fail_unknown(metric->value, metric->path, "unknown evaluation metric", rule.metric,
                     kMetrics);
  }
  rule.at_least = r.number(at_least->value, at_least->path);
}

}  // namespace

void read_train(Reader& r, const Entry& section, TrainConfig& tc) {
  for (const auto& e : r.entries(section.value, section.path, kTrainKeys)) {
    if (e.key == "steps") tc.steps = read_count(r, e, 1);
    if (e.key == "episodes") tc.episodes = read_count(r, e, 0);
    if (e.key == "n_envs") {
      tc.n_envs = r.integer(e.value, e.path, 1);
      if (tc.n_envs > kMaxEnvs)
        r.fail(e.value, e.path, fmt::format("{} envs are too many", tc.n_envs),
               fmt::format("at most {} envs stepped in lockstep", kMaxEnvs));
    }
    if (e.key == "checkpoint_every") tc.checkpoint_every = read_count(r, e, 0);
    if (e.key == "keep_best") tc.keep_best = r.boolean(e.value, e.path);
    if (e.key == "updates_every") tc.updates_every = r.integer(e.value, e.path, 0);
    if (e.key == "seeds") {
      tc.seeds.clear();
      if (e.value.IsSequence()) {
        if (e.value.size() > kMaxSeeds)
          r.fail(e.value, e.path, fmt::format("lists {} seeds", e.value.size()),
                 fmt::format("at most {} seeds", kMaxSeeds));
        const auto items = r.elements(e.value, e.path);
        for (std::size_t i = 0; i < items.size(); ++i)
          tc.seeds.push_back(
              static_cast<std::uint64_t>(r.integer(items[i], index_path(e.path, i), 0)));
        if (tc.seeds.empty())
          r.fail(e.value, e.path, "no seeds", "a list such as [0, 1, 2] or a count");
      } else {
        // `seeds: 3` means seeds 0, 1, 2.
        const int n = r.integer(e.value, e.path, 1);
        if (static_cast<std::size_t>(n) > kMaxSeeds)
          r.fail(e.value, e.path, fmt::format("{} seeds are too many", n),
                 fmt::format("at most {} seeds", kMaxSeeds));
        for (int i = 0; i < n; ++i) tc.seeds.push_back(static_cast<std::uint64_t>(i));
      }
    }
    if (e.key == "eval")
      for (const auto& ee : r.entries(e.value, e.path, {"every", "episodes"})) {
        if (ee.key == "every") tc.eval.every = read_count(r, ee, 0);
        if (ee.key == "episodes") tc.eval.episodes = r.integer(ee.value, ee.path, 1);
      }
    if (e.key == "stop_when") read_stop_rule(r, e, tc.stop_when);
  }
  if (tc.stop_when.active() && tc.eval.every == 0)
    r.fail(section.value, section.path + ".eval.every",
           "is 0, so train.stop_when would only be checked at the end of the budget",
           "eval.every > 0: the rule is tested at every evaluation");
}

}  // namespace rlx::scenario_detail
