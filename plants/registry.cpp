#include "plants/registry.hpp"

#include "core/config/registry.hpp"
#include "plants/cartpole.hpp"
#include "plants/cartpole_gym.hpp"
#include "plants/continuum3.hpp"
#include "plants/crane/crane.hpp"
#include "plants/meur/meur_lateral.hpp"
#include "plants/meur/meur_longitudinal.hpp"
#include "plants/pendulum.hpp"
#include "plants/pendulum_gym.hpp"
#include "plants/robot_leg/robot_leg.hpp"

namespace rlx {

// Sorted by name (tests check it); add a plant here and nowhere else.
const std::vector<PlantEntry>& plant_registry() {
  static const std::vector<PlantEntry> entries = {
      {&CartPole::static_info, &CartPole::make},
      {&CartPoleGym::static_info, &CartPoleGym::make},
      {&Continuum3::static_info, &Continuum3::make},
      {&Crane::static_info, &Crane::make},
      {&MeurLateral::static_info, &MeurLateral::make},
      {&MeurLongitudinal::static_info, &MeurLongitudinal::make},
      {&Pendulum::static_info, &Pendulum::make},
      {&PendulumGym::static_info, &PendulumGym::make},
      {&RobotLeg::static_info, &RobotLeg::make},
  };
  return entries;
}

const PlantEntry& find_plant(const std::string& name) {
  return find_registered(plant_registry(), name, "plant",
                         [](const PlantEntry& e) { return e.info().name; });
}

}  // namespace rlx
