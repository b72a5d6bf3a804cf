#include "plants/registry.hpp"

#include <stdexcept>

#include "core/expr/expression.hpp"
#include "plants/cartpole.hpp"
#include "plants/cartpole_gym.hpp"
#include "plants/continuum3.hpp"
#include "plants/meur_lateral.hpp"
#include "plants/meur_longitudinal.hpp"
#include "plants/pendulum.hpp"
#include "plants/pendulum_gym.hpp"

namespace rlx {

// Sorted by name (tests check it); add a plant here and nowhere else.
const std::vector<PlantEntry>& plant_registry() {
  static const std::vector<PlantEntry> entries = {
      {&CartPole::static_info, &CartPole::make},
      {&CartPoleGym::static_info, &CartPoleGym::make},
      {&Continuum3::static_info, &Continuum3::make},
      {&MeurLateral::static_info, &MeurLateral::make},
      {&MeurLongitudinal::static_info, &MeurLongitudinal::make},
      {&Pendulum::static_info, &Pendulum::make},
      {&PendulumGym::static_info, &PendulumGym::make},
  };
  return entries;
}

const PlantEntry& find_plant(const std::string& name) {
  std::vector<std::string> names;
  for (const PlantEntry& e : plant_registry()) {
    if (e.info().name == name) return e;
    names.push_back(e.info().name);
  }
  std::string msg = "unknown plant '" + name + "'";
  const std::string near = nearest_name(name, names);
  if (!near.empty()) msg += " (did you mean '" + near + "'?)";
  msg += "; valid plants: ";
  for (std::size_t i = 0; i < names.size(); ++i) msg += (i ? ", " : "") + names[i];
  throw std::invalid_argument(msg);
}

}  // namespace rlx
