#pragma once
// The explicit, sorted list of plants: one line per plant, no self-registration, so the list
// is visible in one place and its order (by name) is deterministic.
#include <string>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

struct PlantEntry {
  const PlantInfo& (*info)();
  PlantFactory make;  // from written parameter overrides (name -> text)
};

const std::vector<PlantEntry>& plant_registry();

// Throws std::invalid_argument naming the nearest valid plant and listing all of them.
const PlantEntry& find_plant(const std::string& name);

}  // namespace rlx
