#include "core/sim/plant.hpp"

#include <stdexcept>

namespace rlx {

void Plant::discrete_step(const double*, const double*, double, double*) const {
  throw std::logic_error("plant '" + info().name + "' is continuous: it has no discrete map");
}

}  // namespace rlx
