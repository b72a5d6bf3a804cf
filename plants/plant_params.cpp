#include "plants/plant_params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rlx {

std::vector<double> default_params(const PlantInfo& info) {
  std::vector<double> out;
  out.reserve(info.params.size());
  for (const ParamSpec& p : info.params) out.push_back(p.value);
  return out;
}

std::vector<double> params_with(const PlantInfo& info,
                                std::initializer_list<std::pair<std::string, double>> values) {
  std::vector<double> out = default_params(info);
  for (const auto& [name, value] : values) {
    bool found = false;
    for (std::size_t i = 0; i < info.params.size(); ++i) {
      if (info.params[i].name == name) {
        out[i] = value;
        found = true;
      }
    }
    if (!found)
      throw std::invalid_argument("plant '" + info.name + "' has no parameter '" + name + "'");
  }
  return out;
}

void check_params(const PlantInfo& info, const std::vector<double>& params) {
  if (params.size() != info.params.size()) {
    std::ostringstream msg;
    msg << "plant '" << info.name << "' takes " << info.params.size() << " parameters (";
    for (std::size_t i = 0; i < info.params.size(); ++i)
      msg << (i ? ", " : "") << info.params[i].name;
    msg << "), got " << params.size();
    throw std::invalid_argument(msg.str());
  }
  for (std::size_t i = 0; i < params.size(); ++i) {
    const ParamSpec& spec = info.params[i];
    const double v = params[i];
    std::ostringstream msg;
    msg << "plant '" << info.name << "': parameter '" << spec.name << "' = " << v;
    if (!std::isfinite(v)) throw std::invalid_argument(msg.str() + " is not finite");
    if (spec.is_flag && v != 0.0 && v != 1.0)
      throw std::invalid_argument(msg.str() + " must be 0 or 1");
    if (v < spec.lo || v > spec.hi) {
      msg << " is outside its admissible range [" << spec.lo << ", " << spec.hi << "]";
      if (!spec.unit.empty()) msg << " " << spec.unit;
      throw std::invalid_argument(msg.str());
    }
  }
}

PlantInfo info_with_values(const PlantInfo& info, const std::vector<double>& params) {
  PlantInfo out = info;
  for (std::size_t i = 0; i < out.params.size() && i < params.size(); ++i)
    out.params[i].value = params[i];
  return out;
}

}  // namespace rlx
