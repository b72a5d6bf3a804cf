#pragma once
// The explicit, sorted list of plants (DESIGN principle 4).
#include <string>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

struct PlantEntry {
  const PlantInfo& (*info)();
  PlantFactory make;
};

const std::vector<PlantEntry>& plant_registry();

// Throws std::invalid_argument naming the nearest valid plant and listing all of them.
const PlantEntry& find_plant(const std::string& name);

}  // namespace rlx
