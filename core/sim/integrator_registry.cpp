// The integrator registry and the factory that checks a config against the plant before
// building anything.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/config/registry.hpp"
#include "core/sim/cvode_integrator.hpp"
#include "core/sim/dp45_integrator.hpp"
#include "core/sim/fixed_step_integrator.hpp"
#include "core/sim/integrator.hpp"

namespace rlx {

const std::vector<IntegratorEntry>& integrator_registry() {
  static const std::vector<IntegratorEntry> entries = {
      {"cvode",
       "SUNDIALS CVODE, variable-order BDF with Newton iteration and dense LU; for stiff "
       "plants (restarts at order 1 each control period, since u jumps)",
       "rtol, atol, max_step"},
      {"cvode_adams",
       "SUNDIALS CVODE, variable-order Adams-Moulton with fixed-point iteration; "
       "for smooth non-stiff plants",
       "rtol, atol, max_step"},
      {"discrete",
       "the plant's own discrete-time map x_next = F(x, u, dt); only for discrete plants",
       "(none)"},
      {"dp45",
       "adaptive Dormand-Prince 5(4) with FSAL and PI step-size control; the step-size "
       "guess carries over between control periods",
       "rtol, atol, max_step"},
      {"euler", "explicit Euler, `substeps` equal steps per control period (order 1)", "substeps"},
      {"rk4", "classic fourth-order Runge-Kutta, `substeps` equal steps per control period",
       "substeps"},
  };
  return entries;
}

namespace {

std::string integrator_name(const IntegratorEntry& e) { return e.name; }

void require_tolerances(const std::string& method, const IntegratorConfig& cfg) {
  if (!(cfg.rtol > 0.0 && std::isfinite(cfg.rtol)))
    throw std::invalid_argument(
        fmt::format("integrator '{}': rtol must be a positive number, got {}", method, cfg.rtol));
  if (!(cfg.atol > 0.0 && std::isfinite(cfg.atol)))
    throw std::invalid_argument(
        fmt::format("integrator '{}': atol must be a positive number, got {}", method, cfg.atol));
  if (!(cfg.max_step >= 0.0))
    throw std::invalid_argument(fmt::format(
        "integrator '{}': max_step must be >= 0 (0 = no limit), got {}", method, cfg.max_step));
}

}  // namespace

std::unique_ptr<Integrator> make_integrator(const IntegratorConfig& cfg, const PlantInfo& plant) {
  const std::string method = cfg.method.empty() ? plant.default_integrator : cfg.method;
  const auto& reg = integrator_registry();
  if (cfg.method.empty()) {
    const bool known = std::any_of(reg.begin(), reg.end(),
                                   [&](const IntegratorEntry& e) { return e.name == method; });
    if (!known)
      throw std::invalid_argument(fmt::format(
          "plant '{}' names no valid default integrator ('{}'); set plant.integrator.method to "
          "one of: {}",
          plant.name, method, join_names(registry_names(reg, integrator_name))));
  }
  find_registered(reg, method, "integrator method", integrator_name);

  if (plant.discrete && method != "discrete")
    throw std::invalid_argument(fmt::format(
        "plant '{}' is defined by a discrete-time map, so it needs integrator method 'discrete', "
        "not '{}'",
        plant.name, method));
  if (!plant.discrete && method == "discrete")
    throw std::invalid_argument(fmt::format(
        "integrator method 'discrete' needs a discrete-time plant, but plant '{}' is an ODE; use "
        "one of: cvode, cvode_adams, dp45, euler, rk4",
        plant.name));

  const int n = static_cast<int>(plant.states.size());
  if (method == "euler" || method == "rk4") {
    const int substeps = cfg.substeps == 0 ? plant.default_substeps : cfg.substeps;
    if (substeps < 1)
      throw std::invalid_argument(fmt::format(
          "integrator '{}': substeps must be >= 1 (0 = plant default), got {}", method, substeps));
    if (method == "euler") return std::make_unique<EulerIntegrator>(n, substeps);
    return std::make_unique<Rk4Integrator>(n, substeps);
  }
  if (method == "discrete") return std::make_unique<DiscreteIntegrator>(n);
  require_tolerances(method, cfg);
  if (method == "dp45")
    return std::make_unique<Dp45Integrator>(n, cfg.rtol, cfg.atol, cfg.max_step);
  const auto lmm =
      method == "cvode" ? CvodeIntegrator::Method::kBdf : CvodeIntegrator::Method::kAdams;
  return std::make_unique<CvodeIntegrator>(n, lmm, cfg.rtol, cfg.atol, cfg.max_step);
}

}  // namespace rlx
