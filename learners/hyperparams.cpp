#include <fmt/format.h>

#include <cmath>

#include "core/config_error.hpp"
#include "core/expr/expression.hpp"
#include "core/random/distribution.hpp"
#include "learners/registry.hpp"

namespace rlx {
namespace {

std::string range_text(const HyperParam& p) { return fmt::format("[{}, {}]", p.lo, p.hi); }

}  // namespace

const LearnerSpec& find_learner(const std::string& name) {
  const auto& reg = learner_registry();
  for (const auto& s : reg)
    if (s.name == name) return s;
  std::vector<std::string> names;
  for (const auto& s : reg) names.push_back(s.name);
  const std::string near = nearest_name(name, names);
  throw std::invalid_argument(fmt::format("unknown learner '{}'{}; valid learners: {}", name,
                                          near.empty() ? "" : " (did you mean '" + near + "'?)",
                                          fmt::join(names, ", ")));
}

const HyperParam& HyperParams::param(const std::string& name) const {
  for (const auto& p : spec_.params)
    if (p.name == name) return p;
  throw std::logic_error("learner '" + spec_.name + "' reads undeclared hyperparameter '" + name +
                         "'");
}

std::string HyperParams::raw(const std::string& name) const {
  const HyperParam& p = param(name);
  for (const auto& [k, v] : cfg_.values)
    if (k == name) return v;
  return p.default_value;
}

double HyperParams::number(const std::string& name) const {
  const HyperParam& p = param(name);
  double v;
  try {
    v = parse_constant(raw(name));
  } catch (const std::invalid_argument& e) {
    throw ConfigError("learner." + name, std::string(e.what()) + "; expected a number");
  }
  if (!(v >= p.lo && v <= p.hi))
    throw ConfigError("learner." + name, fmt::format("{} is out of range; expected a value in {}",
                                                     raw(name), range_text(p)));
  return v;
}

long HyperParams::integer(const std::string& name) const {
  const double v = number(name);
  if (v != std::floor(v))
    throw ConfigError("learner." + name, raw(name) + " is not a whole number");
  return static_cast<long>(v);
}

bool HyperParams::boolean(const std::string& name) const {
  const std::string v = trim(raw(name));
  if (v == "true" || v == "True" || v == "1") return true;
  if (v == "false" || v == "False" || v == "0") return false;
  throw ConfigError("learner." + name, "'" + v + "' is not a boolean; expected true or false");
}

std::string HyperParams::text(const std::string& name) const { return trim(raw(name)); }

std::vector<int> HyperParams::int_list(const std::string& name) const {
  const HyperParam& p = param(name);
  std::string v = trim(raw(name));
  if (v.size() < 2 || v.front() != '[' || v.back() != ']')
    throw ConfigError("learner." + name, "'" + v + "' is not a list; expected e.g. [64, 64]");
  v = v.substr(1, v.size() - 2);
  std::vector<int> out;
  std::size_t start = 0;
  while (start <= v.size()) {
    const auto comma = v.find(',', start);
    const std::string item =
        trim(v.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (!item.empty()) {
      double d;
      try {
        d = parse_constant(item);
      } catch (const std::invalid_argument&) {
        throw ConfigError("learner." + name,
                          "'" + item + "' in " + raw(name) + " is not a whole number");
      }
      if (d != std::floor(d) || d < p.lo || d > p.hi)
        throw ConfigError("learner." + name,
                          fmt::format("{} in {} is out of range; expected whole numbers in {}",
                                      item, raw(name), range_text(p)));
      out.push_back(static_cast<int>(d));
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void validate_learner_config(const LearnerConfig& cfg) {
  const LearnerSpec* spec = nullptr;
  try {
    spec = &find_learner(cfg.type);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("learner.type", e.what());
  }
  check_option_values(spec->params, cfg.values, "learner", "learner " + cfg.type);
}

}  // namespace rlx
