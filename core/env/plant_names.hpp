#pragma once
// Private to core/env/: a plant's state and input names, as the env's constructor and its
// sensors and disturbances look them up.
#include <string>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx::env_detail {

// The index of state `name`, or -1.
inline int state_index(const PlantInfo& info, const std::string& name) {
  for (std::size_t i = 0; i < info.states.size(); ++i)
    if (info.states[i].name == name) return static_cast<int>(i);
  return -1;
}

inline std::vector<std::string> state_names(const PlantInfo& info) {
  std::vector<std::string> out;
  for (const auto& s : info.states) out.push_back(s.name);
  return out;
}

inline std::vector<std::string> input_names(const PlantInfo& info) {
  std::vector<std::string> out;
  for (const auto& in : info.inputs) out.push_back(in.name);
  return out;
}

}  // namespace rlx::env_detail
