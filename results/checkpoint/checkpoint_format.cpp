#include "results/checkpoint/checkpoint_format.hpp"

#include <fmt/format.h>

#include "core/io/safetensors.hpp"

namespace rlx {

void stamp_checkpoint_format(TensorStore& store) {
  store.metadata()["rlx.format"] = std::to_string(kCheckpointFormat);
}

int checkpoint_format(const TensorStore& store, const std::string& path) {
  const auto it = store.metadata().find("rlx.format");
  if (it == store.metadata().end()) return 1;
  int format = 0;
  try {
    format = std::stoi(it->second);
  } catch (const std::exception&) {
  }
  if (format < 1 || format > kCheckpointFormat)
    throw CheckpointError(fmt::format(
        "'{}' is a checkpoint of format '{}'; this rlx reads formats 1 to {} (a newer rlx "
        "wrote it?)",
        path, it->second, kCheckpointFormat));
  return format;
}

Scenario stored_scenario(const TensorStore& store, const std::string& path,
                         const std::vector<std::string>& overrides) {
  const int format = checkpoint_format(store, path);
  const auto it = store.metadata().find("rlx.scenario");
  if (it == store.metadata().end())
    throw CheckpointError("'" + path + "' has no rlx.scenario metadata: not an rlx checkpoint");
  try {
    return load_scenario_text(it->second, path + " (stored scenario)", overrides);
  } catch (const ScenarioError& e) {
    if (format == kCheckpointFormat) throw;
    throw ScenarioError(fmt::format(
        "{}\n(the checkpoint is of format {}, written by an earlier rlx whose options this "
        "version no longer takes as written; this rlx writes format {})",
        e.what(), format, kCheckpointFormat));
  }
}

namespace {

void canonicalise(RewardConfig& r) {
  if (!r.term.empty()) r.values = canonical_option_values(find_reward(r.term).params, r.values);
  for (RewardConfig& child : r.terms) canonicalise(child);
}

// The scenario written with every option value in one spelling, so that two texts that mean
// the same scenario compare equal.
std::string canonical_yaml(const std::string& text) {
  Scenario s = load_scenario_text(text, "stored scenario");
  if (!s.learner.type.empty())
    s.learner.values =
        canonical_option_values(find_learner(s.learner.type).params, s.learner.values);
  canonicalise(s.reward);
  return scenario_to_yaml(s);
}

}  // namespace

bool stores_scenario(const TensorStore& store, const std::string& scenario_yaml) {
  const auto it = store.metadata().find("rlx.scenario");
  if (it == store.metadata().end()) return false;
  if (it->second == scenario_yaml) return true;
  if (store.metadata().count("rlx.format")) return false;  // same format: the text decides
  try {
    return canonical_yaml(it->second) == canonical_yaml(scenario_yaml);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace rlx
