#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>
#include <limits>

#include "cli/commands.hpp"
#include "core/config/registry.hpp"
#include "core/sim/integrator.hpp"
#include "learners/registry.hpp"
#include "plants/registry.hpp"
#include "rewards/registry.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"

namespace rlx::cli {
namespace {

std::string range(double lo, double hi) {
  if (!std::isfinite(lo) && !std::isfinite(hi)) return "unbounded";
  return fmt::format("[{}, {}]", std::isfinite(lo) ? fmt::format("{:.6g}", lo) : "-inf",
                     std::isfinite(hi) ? fmt::format("{:.6g}", hi) : "inf");
}

void print_options(const std::string& title, const std::vector<OptionInfo>& options);

// `s` padded to `width`, then one space: a column that stays apart from the next even when
// `s` is longer than the column (a default of 3.141592653589793).
std::string column(const std::string& s, std::size_t width) {
  return s + std::string(s.size() < width ? width - s.size() + 1 : 1, ' ');
}

// The width of a name column: its longest name, at least `least`.
template <class Entries, class NameOf>
std::size_t name_width(const Entries& entries, NameOf name, std::size_t least) {
  std::size_t w = least;
  for (const auto& e : entries) w = std::max(w, name(e).size());
  return w;
}

void print_quantities(const char* title, const std::vector<Quantity>& qs) {
  std::cout << "  " << title << ":\n";
  for (const auto& q : qs)
    std::cout << fmt::format("    {:<10} [{}] {} {}\n", q.name, q.unit.empty() ? "-" : q.unit,
                             range(q.lo, q.hi), q.doc);
}

void print_plant(const PlantInfo& p, bool full, std::size_t width = 18) {
  std::cout << column(p.name, width) << p.summary << "\n";
  if (!full) return;
  std::cout << "  implements: " << p.equation << "\n";
  print_quantities("states", p.states);
  print_quantities("inputs", p.inputs);
  if (!p.outputs.empty()) print_quantities("outputs (computed from the state)", p.outputs);
  if (!p.params.empty()) print_options("params (plant.params.<name>)", p.params);
  std::cout << fmt::format(
      "  default: integrator {}{}, dt {} s\n", p.default_integrator,
      p.default_substeps > 1 ? fmt::format(" ({} substeps)", p.default_substeps) : std::string(),
      p.default_dt);
  if (!p.assumptions.empty()) std::cout << "  assumptions: " << p.assumptions << "\n";
}

// An option's kind with its range or choices: "number > 0", "integer [0, 1]",
// "choice linear|quadratic", "formula".
std::string option_kind(const OptionInfo& p) {
  const bool lo = std::isfinite(p.lo), hi = std::isfinite(p.hi);
  switch (p.kind) {
    case OptionKind::expression:
      return "formula";
    case OptionKind::choice:
      return "choice " + fmt::format("{}", fmt::join(p.choices, "|"));
    case OptionKind::number:
    case OptionKind::integer: {
      const std::string k = p.kind == OptionKind::number ? "number" : "integer";
      if (lo && hi) return k + " " + range(p.lo, p.hi);
      if (lo && p.lo > 0 && p.lo == std::numeric_limits<double>::denorm_min()) return k + " > 0";
      if (lo) return fmt::format("{} >= {}", k, p.lo);
      if (hi) return fmt::format("{} <= {}", k, p.hi);
      return k;
    }
    case OptionKind::boolean:
      return "boolean";
    case OptionKind::text:
      return "text";
    case OptionKind::int_list:
      return "list " + range(p.lo, p.hi);
  }
  return "?";
}

// One line per option, from its schema: name, kind and range or choices, default, meaning,
// unit. The same for plant parameters, reward parameters and hyperparameters. The default's
// column is as wide as the table's longest default (up to 20 characters).
void print_options(const std::string& title, const std::vector<OptionInfo>& options) {
  std::cout << "  " << title << ":\n";
  auto default_of = [](const OptionInfo& p) { return p.required ? "(required)" : p.default_value; };
  const std::size_t def_width = std::min<std::size_t>(
      20, name_width(
              options, [&](const OptionInfo& p) { return default_of(p); }, 12));
  for (const auto& p : options) {
    const std::string bracketed = "[" + p.unit + "]";
    const bool in_doc = p.doc.find(bracketed) != std::string::npos;
    const std::string unit = p.unit.empty() || in_doc ? "" : " " + bracketed;
    std::cout << "    " << column(p.name, 24) << column(option_kind(p), 24) << "default "
              << column(default_of(p), def_width) << p.doc << unit << "\n";
  }
}

void print_reward(const RewardSpec& r, bool full) {
  std::cout << column(r.name, 20) << r.summary << "\n";
  if (!full) return;
  std::cout << "  formula: " << r.formula << "\n";
  if (!r.seed.empty()) std::cout << "  seed: " << r.seed << "\n";
  if (r.combinator) std::cout << "  takes: terms: [...], weights: [...]\n";
  print_options("params (reward.<name>)", r.params);
}

template <class Entries, class NameOf>
int unknown(const std::string& kind, const std::string& name, const Entries& entries, NameOf nm) {
  spdlog::error("{}", unknown_name_message(kind, name, registry_names(entries, nm)));
  return 2;
}

}  // namespace

int run_list(const std::string& what, const std::string& name) {
  if (what == "plants") {
    const auto& reg = plant_registry();
    if (name.empty()) {
      const std::size_t w = name_width(
          reg, [](const PlantEntry& e) { return e.info().name; }, 18);
      for (const auto& e : reg) print_plant(e.info(), false, w);
      std::cout << column("ode", w)
                << "a plant written in the scenario: states, inputs, parameters and "
                   "derivatives as formulas (docs/extending.md)\n";
      std::cout << column("mujoco", w)
                << "any MuJoCo model file (MJCF): joints as states, actuators as "
                   "inputs, sensors as outputs (docs/extending.md)\n";
      std::cout << "\n`rlx list plants NAME` shows states, inputs, parameters and equations;\n"
                   "`rlx list plants SCENARIO.yaml` those of the scenario's plant (an ode or "
                   "mujoco plant too).\n";
      return 0;
    }
    if (name.size() > 5 && (name.ends_with(".yaml") || name.ends_with(".yml"))) {
      try {
        print_plant(plant_info(load_scenario(name).plant), true);
        return 0;
      } catch (const std::exception& e) {
        spdlog::error("{}", e.what());
        return 2;
      }
    }
    for (const auto& e : reg)
      if (e.info().name == name) {
        print_plant(e.info(), true);
        return 0;
      }
    return unknown("plant", name, reg, [](const PlantEntry& e) { return e.info().name; });
  }
  if (what == "rewards") {
    const auto& reg = reward_registry();
    for (const auto& r : reg)
      if (name.empty() || r.name == name) print_reward(r, true);
    if (!name.empty()) {
      for (const auto& r : reg)
        if (r.name == name) return 0;
      return unknown("reward term", name, reg, [](const RewardSpec& r) { return r.name; });
    }
    return 0;
  }
  if (what == "integrators") {
    const auto& reg = integrator_registry();
    for (const auto& e : reg)
      if (name.empty() || e.name == name)
        std::cout << fmt::format("{:<12} {}\n             options: {}\n", e.name, e.summary,
                                 e.options);
    if (!name.empty()) {
      for (const auto& e : reg)
        if (e.name == name) return 0;
      return unknown("integrator", name, reg, [](const IntegratorEntry& e) { return e.name; });
    }
    return 0;
  }
  // learners
  const auto& reg = learner_registry();
  const std::size_t w = name_width(
      reg, [](const LearnerSpec& l) { return l.name; }, 10);
  for (const auto& l : reg) {
    if (!name.empty() && l.name != name) continue;
    std::cout << column(l.name, w) << l.summary << "\n";
    if (name.empty()) continue;
    std::cout << "  follows: " << l.source << "\n";
    std::cout << "  actions: " << (l.continuous_actions ? "continuous" : "discrete")
              << (l.on_policy ? ", on-policy (train.n_envs > 1 allowed)" : ", off-policy") << "\n";
    std::cout << "  updates.csv: every "
              << (l.updates_every == 1 ? std::string("update")
                                       : std::to_string(l.updates_every) + "th update")
              << " unless train.updates_every is set\n";
    print_options("hyperparameters (learner.<name>)", l.params);
  }
  if (name.empty()) {
    std::cout << "\n`rlx list learners NAME` shows every hyperparameter with its default.\n";
    return 0;
  }
  for (const auto& l : reg)
    if (l.name == name) return 0;
  return unknown("learner", name, reg, [](const LearnerSpec& l) { return l.name; });
}

}  // namespace rlx::cli
