#include "results/sweep/grid_change.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>

#include "results/train/train_run.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/yaml_diff.hpp"
#include "scenarios/yaml_reader.hpp"

namespace rlx {

namespace {

std::string list_text(const std::vector<std::string>& v) {
  return fmt::format("[{}]", fmt::join(v, ", "));
}

std::vector<std::string> metric_names(const SweepManifest& m) {
  std::vector<std::string> names;
  for (const auto& metric : m.metrics) names.push_back(metric.name);
  return names;
}

// The first setting whose varied values differ, as "setting 3 (learner.gamma): 0.99 then, 0.9
// now"; empty when the settings are the same.
std::string settings_change(const SweepManifest& before, const SweepManifest& now) {
  const std::size_t n = std::min(before.settings.size(), now.settings.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < now.keys.size() && k < before.settings[i].size(); ++k)
      if (before.settings[i][k] != now.settings[i][k])
        return fmt::format("setting {} has {} = {} in the sweep, {} now", i, now.keys[k],
                           before.settings[i][k], now.settings[i][k]);
  if (before.settings.size() != now.settings.size())
    return fmt::format("the sweep has {} settings, the grid now {}", before.settings.size(),
                       now.settings.size());
  return {};
}

// The first key in which a setting's scenario now differs from the config.yaml its trials
// wrote (the base scenario or a --set value was edited); empty when no trial on disk shows one.
std::string scenario_change(const SweepManifest& before, const Grid& g,
                            const std::string& out_dir) {
  namespace fs = std::filesystem;
  for (std::size_t i = 0; i < g.settings.size() && i < before.settings.size(); ++i)
    for (const std::uint64_t seed : before.seeds) {
      const std::string config =
          trial_dir(out_dir + "/" + before.setting_dir(i), seed) + "/config.yaml";
      std::error_code ec;
      if (!fs::is_regular_file(config, ec)) continue;
      Scenario s = g.settings[i].scenario;
      s.train.seeds = {seed};  // as train_trial writes it
      if (const auto d =
              first_yaml_difference(scenario_detail::read_text_file(config), scenario_to_yaml(s)))
        return fmt::format("{} is {} in the sweep's trials, {} now", d->key, d->first, d->second);
      break;  // this setting's scenario is unchanged; look at the next one
    }
  return {};
}

}  // namespace

std::string describe_grid_change(const SweepManifest& before, const SweepManifest& now,
                                 const Grid& g, const std::string& out_dir) {
  if (before.keys != now.keys)
    return fmt::format("the grid varies {} in the sweep, {} now", list_text(before.keys),
                       list_text(now.keys));
  if (std::string s = settings_change(before, now); !s.empty()) return s;
  if (before.seeds != now.seeds)
    return fmt::format("train.seeds is [{}] in the sweep, [{}] now", fmt::join(before.seeds, ", "),
                       fmt::join(now.seeds, ", "));
  if (metric_names(before) != metric_names(now))
    return fmt::format("the metrics are {} in the sweep, {} now", list_text(metric_names(before)),
                       list_text(metric_names(now)));
  if (std::string s = scenario_change(before, g, out_dir); !s.empty()) return s;
  return "a metric's definition, or the scenario of a setting no trial has written yet, was "
         "edited";
}

}  // namespace rlx
