#pragma once
// Helpers every plant factory shares: parameter vectors are ordered as PlantInfo::params.
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

// The documented defaults, in the order of info.params.
std::vector<double> default_params(const PlantInfo& info);

// Defaults with some values replaced by name; throws std::invalid_argument for an unknown name.
std::vector<double> params_with(const PlantInfo& info,
                                std::initializer_list<std::pair<std::string, double>> values);

// Throws std::invalid_argument naming the plant and parameter when the count is wrong, a
// value is not finite, lies outside [lo, hi], or a flag is not 0 or 1.
void check_params(const PlantInfo& info, const std::vector<double>& params);

// A copy of `info` whose params carry `params` as their values (the instance's own info).
PlantInfo info_with_values(const PlantInfo& info, const std::vector<double>& params);

inline double clip(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

}  // namespace rlx
