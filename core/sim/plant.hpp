#pragma once
// A plant is a const function plus the data that describes it (DESIGN principle 1):
// state lives in the runner, never in the plant. No RNG, no counters, no rewards here.
#include <limits>
#include <memory>
#include <string>
#include <vector>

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

// A physical parameter with its default (from the seed's table) and admissible range.
struct ParamSpec {
  std::string name;
  std::string unit;
  std::string doc;
  double value = 0.0;
  double lo = -kInf;
  double hi = kInf;
  bool is_flag = false;  // a yes/no switch (e.g. `linear`), stored as 0 or 1
};

struct PlantInfo {
  std::string name;
  std::string summary;   // one line for `rlx list plants`
  std::string equation;  // the seed equation(s) implemented, e.g. "001 eq. (3.1), Table 3.1"
  std::string assumptions;
  std::vector<Quantity> states;
  std::vector<Quantity> inputs;
  std::vector<ParamSpec> params;
  std::string default_integrator;  // euler | rk4 | dp45 | cvode | cvode_adams | discrete
  int default_substeps = 1;
  double default_dt = 0.02;  // control period [s]
  bool discrete = false;     // true: defined by a discrete-time map, not an ODE
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual const PlantInfo& info() const = 0;

  // dx/dt = f(t, x, u). Pure and allocation-free; x, u, dxdt have the sizes in info().
  virtual void rhs(double t, const double* x, const double* u, double* dxdt) const = 0;

  // For plants defined by a discrete map (Gymnasium twins): x_next = F(x, u, dt).
  virtual void discrete_step(const double* x, const double* u, double dt, double* x_next) const;

  // Makes a sampled initial state consistent, e.g. a tip position from the curvatures.
  virtual void complete_state(double* /*x*/) const {}

  // Current parameter values, in the order of info().params.
  virtual std::vector<double> param_values() const = 0;

  int n_states() const { return static_cast<int>(info().states.size()); }
  int n_inputs() const { return static_cast<int>(info().inputs.size()); }
};

// Builds a plant from parameter values ordered as its PlantInfo::params.
using PlantFactory = std::unique_ptr<Plant> (*)(const std::vector<double>& params);

}  // namespace rlx
