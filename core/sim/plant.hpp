#pragma once
// A plant is a const function plus the data that describes it: state lives in the runner,
// never in the plant, so one plant instance can serve many environments. No RNG, no counters,
// no rewards here.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/config/schema.hpp"

namespace rlx {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// A state or input channel.
struct Quantity {
  std::string name;
  std::string unit;
  std::string doc;
  double lo = -kInf;  // bounds: inputs are clipped to them; states are documented ranges
  double hi = kInf;
};

struct PlantInfo {
  std::string name;
  std::string summary;   // one line for `rlx list plants`
  std::string equation;  // the seed equation(s) implemented, e.g. "001 eq. (3.1), Table 3.1"
  std::string assumptions;
  std::vector<Quantity> states;
  std::vector<Quantity> inputs;
  // Named values computed from the state (a simulator's contact flags, a body's pose): in the
  // env's variable table after the states, for observations, rewards, termination and metrics.
  // Empty for ODE plants.
  std::vector<Quantity> outputs;
  // The physical parameters (plant.params.<name>): the plant's Schema<XxxParams>::describe(),
  // defaults from the seed's table, each with unit, doc and admissible range.
  std::vector<OptionInfo> params;
  std::string default_integrator;  // euler | rk4 | dp45 | cvode | cvode_adams | discrete
  int default_substeps = 1;
  double default_dt = 0.02;  // control period [s]
  bool discrete = false;     // true: defined by a discrete-time map, not an ODE
};

// Scratch memory of a plant that steps a simulator (MuJoCo's mjData): made by the plant,
// owned by its caller (one per env or integrator, never shared between threads) and rewritten
// from the state vector on every call, so it carries nothing from one call to the next. The
// full simulator state lives in the state vector; checkpoints and --resume need nothing else.
class PlantWorkspace {
 public:
  virtual ~PlantWorkspace() = default;
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual const PlantInfo& info() const = 0;

  // dx/dt = f(t, x, u). Pure and allocation-free; x, u, dxdt have the sizes in info().
  virtual void rhs(double t, const double* x, const double* u, double* dxdt) const = 0;

  // For plants defined by a discrete map (Gymnasium twins): x_next = F(x, u, dt).
  virtual void discrete_step(const double* x, const double* u, double dt, double* x_next) const;

  // A simulator plant's scratch memory; nullptr (the default) for plants that need none.
  virtual std::unique_ptr<PlantWorkspace> make_workspace() const { return nullptr; }
  // discrete_step with the caller's workspace (from make_workspace(); nullptr when it made
  // none). The default ignores it.
  virtual void discrete_step_with(PlantWorkspace* /*ws*/, const double* x, const double* u,
                                  double dt, double* x_next) const {
    discrete_step(x, u, dt, x_next);
  }
  // The outputs of info().outputs at state x, into y. A function of x alone.
  virtual void outputs(PlantWorkspace* /*ws*/, const double* /*x*/, double* /*y*/) const {}

  // Makes a sampled initial state consistent, e.g. a tip position from the curvatures.
  virtual void complete_state(double* /*x*/) const {}

  // This instance's parameter values as text, every one in the order of info().params (the
  // schema's write()): the resolved config, and building from them gives the same plant.
  virtual OptionValues param_values() const = 0;

  int n_states() const { return static_cast<int>(info().states.size()); }
  int n_inputs() const { return static_cast<int>(info().inputs.size()); }
  int n_outputs() const { return static_cast<int>(info().outputs.size()); }
};

// Builds a plant from written overrides of its parameters (name -> text), read through the
// plant's schema: ConfigError("plant.params.<name>", ...) for an unknown name (with the
// nearest valid one), a wrong type or a value out of range.
using PlantFactory = std::unique_ptr<Plant> (*)(const OptionValues& values);

// The parameter values as numbers, for formulas (booleans as 0 / 1), by name in the order of
// info().params; options that are not numeric are left out.
std::vector<std::pair<std::string, double>> param_numbers(const Plant& plant);

// An input limited to its bounds [lo, hi].
inline double clip(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

}  // namespace rlx
