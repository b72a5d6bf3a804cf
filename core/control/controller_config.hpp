#pragma once
// Settings of the scripted controllers used by `rlx simulate` (not used in training).
#include <string>
#include <utility>
#include <vector>

namespace rlx {

// Scripted controllers for `rlx simulate` (not used in training).
struct LqrConfig {
  std::vector<double> q;  // diagonal of Q (one per state); empty = identity
  std::vector<double> r;  // diagonal of R (one per input); empty = identity
  // Set point: state name -> value (unnamed states 0). It must be an equilibrium with zero
  // input (upright pendulums, the MEUR plants); the controller is u = -K (x - x_goal).
  std::vector<std::pair<std::string, double>> goal;
  // true: design on the zero-order-hold discretisation at the control period (discrete
  // Riccati equation) instead of the continuous one. Needed when dt is not small against
  // the unstable time constant (MEUR longitudinal: 1/10.6 s against dt = 0.1 s).
  bool sampled = false;

  bool operator==(const LqrConfig&) const = default;
};
struct PdConfig {
  std::string input;  // plant input name; "" = the first input
  std::string error;  // formula of the error to drive to zero, e.g. "theta"
  std::string rate;   // formula of its rate, e.g. "omega"
  double kp = 0.0;
  double kd = 0.0;  // u = -(kp * error + kd * rate)

  bool operator==(const PdConfig&) const = default;
};
struct ControlConfig {
  LqrConfig lqr;
  std::vector<PdConfig> pd;

  bool operator==(const ControlConfig&) const = default;
};

}  // namespace rlx
