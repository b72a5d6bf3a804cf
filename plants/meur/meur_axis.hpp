#pragma once
// What the two MEUR unicycle axes (002 sec. 2.1) have in common: the state [body angle from
// upright, its rate, wheel angle relative to the body, its rate], one motor torque as input,
// and the thesis' integration (RK4 with a 0.1 s step).
#include <string>

#include "core/sim/plant.hpp"

namespace rlx {

struct MeurAxisChannels {
  const char* angle;       // body angle, e.g. "theta_r"; its rate is "d" + angle
  const char* axis;        // the rotation it measures, e.g. "roll"
  const char* wheel;       // wheel angle, e.g. "phi_rw"; its rate is "d" + wheel
  const char* wheel_kind;  // e.g. "reaction-wheel"
  const char* torque;      // the input, e.g. "tau_lat", the wheel motor's torque
  double tau_max;          // the input bound of the default parameters [N m]
};

// Fills the states, the input and the integration defaults of `i`.
inline void describe_meur_axis(PlantInfo& i, const MeurAxisChannels& c) {
  const std::string axis = c.axis, wheel = c.wheel_kind;
  i.states = {
      {c.angle, "rad", axis + " angle from upright", -kInf, kInf},
      {std::string("d") + c.angle, "rad/s", axis + " rate", -kInf, kInf},
      {c.wheel, "rad", wheel + " angle relative to the body", -kInf, kInf},
      {std::string("d") + c.wheel, "rad/s", wheel + " rate relative to the body", -kInf, kInf},
  };
  i.inputs = {{c.torque, "N m", wheel + " motor torque", -c.tau_max, c.tau_max}};
  i.default_integrator = "rk4";  // the thesis: RK4 with a 0.1 s step
  i.default_substeps = 1;
  i.default_dt = 0.1;
}

}  // namespace rlx
