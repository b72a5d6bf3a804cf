#pragma once
// Integrators advance a plant over one control period with the input held constant
// (zero-order hold). Chosen per scenario as `plant.integrator.method`.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/sim/plant.hpp"

namespace rlx {

struct IntegratorConfig {
  std::string method;   // "" = the plant's documented default
  double rtol = 1e-6;   // dp45, cvode, cvode_adams
  double atol = 1e-9;   // dp45, cvode, cvode_adams
  int substeps = 0;     // euler, rk4: fixed steps per control period (0 = plant default)
  double max_step = 0;  // dp45, cvode*: largest internal step [s] (0 = no limit)

  bool operator==(const IntegratorConfig&) const = default;
};

// A solver failure (step size underflow, CVODE error flag, non-finite state). The trial
// that meets it is recorded as failed with this message.
class IntegrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IntegratorStats {
  long rhs_evals = 0;
  long steps = 0;           // internal steps taken
  long rejected_steps = 0;  // adaptive methods only
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Advances x (in place) from t to t + dt with input u held constant.
  virtual void advance(const Plant& plant, double t, double dt, const double* u, double* x) = 0;
  // Forget history (step-size guess, CVODE memory) at the start of an episode.
  virtual void reset() {}
  // Memory carried between control periods (dp45's step-size proposal), for checkpoints:
  // a resumed run must continue bit for bit.
  virtual std::vector<double> memory() const { return {}; }
  virtual void set_memory(const std::vector<double>& /*m*/) {}
  virtual const IntegratorStats& stats() const = 0;
  virtual std::string name() const = 0;
};

struct IntegratorEntry {
  std::string name;
  std::string summary;
  std::string options;  // which IntegratorConfig fields apply
};

// Sorted registry of methods.
const std::vector<IntegratorEntry>& integrator_registry();

// Throws std::invalid_argument listing the valid names for an unknown method.
std::unique_ptr<Integrator> make_integrator(const IntegratorConfig& cfg, const PlantInfo& plant);

}  // namespace rlx
