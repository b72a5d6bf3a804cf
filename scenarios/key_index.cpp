#include "scenarios/key_index.hpp"

#include <algorithm>

#include "learners/registry.hpp"
#include "scenarios/section_keys.hpp"

namespace rlx {

std::vector<std::string> scenario_keys_ending_in(const std::string& leaf) {
  std::vector<std::string> out;
  auto add = [&](const std::string& section, const std::string& key) {
    const std::string full = section + "." + key;
    if (key == leaf && std::find(out.begin(), out.end(), full) == out.end()) out.push_back(full);
  };
  for (const auto& k : scenario_detail::kTrainKeys) add("train", k);
  for (const auto& k : scenario_detail::kEnvKeys) add("env", k);
  for (const char* k : {"dt", "integrator"}) add("plant", k);
  for (const auto& l : learner_registry())
    for (const auto& p : l.params) add("learner", p.name);
  return out;
}

}  // namespace rlx
