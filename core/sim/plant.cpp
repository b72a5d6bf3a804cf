#include "core/sim/plant.hpp"

#include <stdexcept>

namespace rlx {

void Plant::discrete_step(const double*, const double*, double, double*) const {
  throw std::logic_error("plant '" + info().name + "' is continuous: it has no discrete map");
}

std::vector<std::pair<std::string, double>> param_numbers(const Plant& plant) {
  const std::vector<OptionInfo>& options = plant.info().params;
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [name, text] : plant.param_values()) {
    const OptionInfo* info = nullptr;
    for (const OptionInfo& o : options)
      if (o.name == name) info = &o;
    if (!info)
      throw std::logic_error("plant '" + plant.info().name + "': value of unlisted parameter '" +
                             name + "'");
    switch (info->kind) {
      case OptionKind::number:
        out.emplace_back(name, parse_number_text(text, *info));
        break;
      case OptionKind::integer:
        out.emplace_back(name, static_cast<double>(parse_integer_text(text, *info)));
        break;
      case OptionKind::boolean:
        out.emplace_back(name, parse_boolean_text(text) ? 1.0 : 0.0);
        break;
      default:
        break;
    }
  }
  return out;
}

}  // namespace rlx
