// What the robot_leg plant is, for its users and `rlx list plants robot_leg`: every parameter
// with its unit, range and source (the brief's suggestion [S] or ours), and the states, inputs
// and outputs with their units and bounds. The simulation is plants/robot_leg/robot_leg.cpp.
#include <numbers>
#include <string>

#include "plants/robot_leg/robot_leg.hpp"

namespace rlx {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

const Schema<RobotLegParams>& RobotLeg::schema() {
  using P = RobotLegParams;
  static const Schema<P> s =
      Schema<P>("plant robot_leg")
          .number("l1", &P::l1, "m",
                  "link 1 (shank with the foot): sole to knee; brief's suggestion [S] (the "
                  "paper's table was not retrievable)",
                  0.05, 2.0)
          .number("l2", &P::l2, "m", "link 2 (thigh): knee to hip; brief's suggestion [S]", 0.05,
                  2.0)
          .number("l3", &P::l3, "m",
                  "link 3 (trunk and head): hip to head tip; brief's suggestion [S]", 0.05, 2.0)
          .number("m1", &P::m1, "kg",
                  "mass of link 1 (shank and foot), centre of mass at its midpoint, inertia of a "
                  "uniform rod m l^2/12; brief's suggestion [S]",
                  0.01, 100)
          .number("m2", &P::m2, "kg", "mass of link 2 (thigh), as m1; brief's suggestion [S]", 0.01,
                  100)
          .number("m3", &P::m3, "kg",
                  "mass of link 3 (trunk and head), as m1; brief's suggestion [S]", 0.01, 100)
          .number("foot_length", &P::foot_length, "m",
                  "length of the flat foot plate, centred under the ankle and rigid with link 1 "
                  "(no ankle joint); brief's suggestion [S]. The quasi-static check "
                  "(docs/plants.md) finds no static path from lying to standing at 0.08",
                  0.0, 1.0)
          .number("foot_thickness", &P::foot_thickness, "m",
                  "thickness of the foot plate, inside l1 (the sole is link 1's lower end); ours",
                  0.001, 0.1)
          .number("link_radius", &P::link_radius, "m",
                  "capsule radius of the three links (the foot plate is as wide); ours: 0.04 = "
                  "half the foot length, so that lying straight on the back (or front) the plate's "
                  "edge and the links rest on the floor together",
                  0.005, 0.2)
          .number("hip_min", &P::hip_min, "deg",
                  "hip range theta1 >= hip_min (negative: the trunk folds forward); brief's "
                  "suggestion [S]",
                  -180, 0)
          .number("hip_max", &P::hip_max, "deg",
                  "hip range theta1 <= hip_max (0 = straight); brief's suggestion [S]", 0, 180)
          .number("knee_min", &P::knee_min, "deg",
                  "knee range theta2 >= knee_min (0 = straight); brief's suggestion [S]", -180, 180)
          .number("knee_max", &P::knee_max, "deg",
                  "knee range theta2 <= knee_max (positive: the shank folds behind the thigh); "
                  "brief's suggestion [S]",
                  -180, 180)
          .number("tau1_max", &P::tau1_max, "N m",
                  "hip torque limit: input tau1 in [-tau1_max, tau1_max]; brief's suggestion [S]",
                  0.0, 1000)
          .number("tau2_max", &P::tau2_max, "N m",
                  "knee torque limit: input tau2 in [-tau2_max, tau2_max]; brief's suggestion [S]",
                  0.0, 1000)
          .number("joint_damping", &P::joint_damping, "N m s/rad",
                  "viscous friction of the hip and the knee; brief's suggestion [S]", 0.0, 100)
          .number("friction", &P::friction, "-",
                  "sliding friction coefficient of the floor contacts; brief's suggestion [S]", 0.0,
                  5.0)
          .number("physics_dt", &P::physics_dt, "s",
                  "MuJoCo time step (semi-implicit Euler); the control period dt is split into "
                  "round(dt / physics_dt) steps; brief's suggestion [S]",
                  1e-5, 0.01)
          .boolean("rk4", &P::rk4,
                   "MuJoCo's integrator: false (default): MuJoCo's semi-implicit Euler, first "
                   "order (free flight loses m g^2 t physics_dt / 2 of energy, docs/plants.md); "
                   "true: RK4 (4 evaluations per step; energy kept to 1e-11 in free flight); ours")
          .number("contact_timeconst", &P::contact_timeconst, "s",
                  "floor contact softness (MuJoCo solref time constant, damping ratio 1; at "
                  "least 2 physics_dt); ours: 0.005 lets the robot at rest sink under 0.5 mm "
                  "(docs/plants.md)",
                  1e-4, 1.0)
          .number("limit_timeconst", &P::limit_timeconst, "s",
                  "joint-limit softness (MuJoCo solreflimit time constant, damping ratio 1); "
                  "MuJoCo takes at least 2 physics steps (it stiffens no constraint beyond "
                  "that); ours: 0.002 = 2 physics_dt, the stiffest stop: a link driven into it "
                  "at full torque (up to 70 rad/s) passes it by under 2 deg (docs/plants.md)",
                  1e-4, 1.0)
          .number("contact_tol", &P::contact_tol, "m",
                  "a body whose lowest point is within this height of the floor touches it "
                  "(outputs c_foot, c_shank, c_thigh, c_trunk); ours",
                  0.0, 0.1)
          .number("upright_height", &P::upright_height, "-",
                  "the state t_up counts the time the head height Y stays at or above "
                  "upright_height x L (a fraction of L); ours",
                  0.0, 1.0)
          .boolean("hip_locked", &P::hip_locked,
                   "the one-joint task (brief section 8 [S]): true: the hip is welded straight "
                   "(theta1 = 0) and the knee alone acts: no states hip, dhip, warm4 and no input "
                   "tau1 (the outputs keep their names, theta1 = dtheta1 = 0)");
  return s;
}

const PlantInfo& RobotLeg::static_info() {
  static const PlantInfo info = [] {
    PlantInfo i;
    i.name = "robot_leg";
    i.summary =
        "three-link, two-joint robot standing up from the floor (000, Morimoto and Doya), MuJoCo";
    i.equation =
        "000 slides 8-13 (Morimoto and Doya, RAS 36:37-51, 2001): planar shank with a flat foot, "
        "thigh and trunk, knee and hip motors, floor contacts of every link; the brief's "
        "MuJoCo alternative (robot_leg_000.md sections 2-3): M(q) qdd + C qd + G = S^T tau + "
        "J_c^T f_c - D qd";
    i.assumptions =
        "A discrete map: MuJoCo 2.2 (semi-implicit Euler) steps the control period in "
        "round(dt / physics_dt) steps (integrator 'discrete'). The state is the full simulator "
        "state (qpos, qvel, qacc_warmstart) and two monitors, t_up and y_peak, updated at the "
        "end of each control step. Planar in x-z, z up, floor at z = 0; the robot faces -x. "
        "Every angle turns a link's upper end towards +x when positive (rotation about +y): phi "
        "is link 1's absolute angle from vertical, knee = theta2 and hip = theta1 relative "
        "(absolute angles phi, phi + theta2, phi + theta2 + theta1). Upright: phi = theta1 = "
        "theta2 = 0; lying on the back: phi = +pi/2, theta1 = theta2 = 0 (on the front: -pi/2). "
        "x, z are the sole centre's position (the root of the model, on link 1; l1 runs from "
        "the sole to the knee). complete_state sets z so that the lowest point of the body "
        "rests on the floor, and the warm start to 0: a scenario sets phi, knee, hip (and "
        "velocities). Capsule links, a box foot, centres of mass at the link midpoints, rod "
        "inertias; each link collides with the floor, never with another link. The paper's "
        "parameters are not known: the defaults are the brief's suggestions [S] or ours (each "
        "parameter says which).";
    i.states = {
        {"x", "m", "sole centre (link 1's root), horizontal position (MuJoCo slide x)"},
        {"z", "m",
         "sole centre height (MuJoCo slide z); set by complete_state so the body rests on the "
         "floor"},
        {"phi", "rad",
         "link 1 (shank) absolute angle from vertical, positive = its top towards +x (backwards); "
         "the output theta0; not wrapped",
         -kPi, kPi},
        {"knee", "rad", "knee angle theta2 (0 straight, positive = the shank folds behind)", 0.0,
         150.0 * kPi / 180.0},
        {"hip", "rad", "hip angle theta1 (0 straight, negative = the trunk folds forward)",
         -150.0 * kPi / 180.0, 30.0 * kPi / 180.0},
        {"dx", "m/s", "velocity of x"},
        {"dz", "m/s", "velocity of z"},
        {"dphi", "rad/s", "velocity of phi"},
        {"dknee", "rad/s", "velocity of knee"},
        {"dhip", "rad/s", "velocity of hip"},
    };
    for (int k = 0; k < 5; ++k)
      i.states.push_back({"warm" + std::to_string(k), "-",
                          "MuJoCo solver warm start (qacc_warmstart), kept so a resumed run "
                          "continues bit for bit"});
    i.states.push_back({"t_up", "s",
                        "time the head has been continuously upright: Y >= upright_height L at "
                        "the end of a control step adds dt, else t_up = 0",
                        0.0, kInf});
    i.states.push_back(
        {"y_peak", "m", "the highest head height Y of the episode so far", 0.0, kInf});
    i.inputs = {
        {"tau1", "N m", "hip torque (positive turns the trunk towards +x)", -3.0, 3.0},
        {"tau2", "N m", "knee torque (positive flexes the knee)", -3.0, 3.0},
    };
    i.outputs = {
        {"theta0", "rad", "pitch: link 1's angle from vertical (= phi)"},
        {"theta1", "rad", "hip angle (= hip; 0 with hip_locked)"},
        {"theta2", "rad", "knee angle (= knee)"},
        {"dtheta0", "rad/s", "pitch rate"},
        {"dtheta1", "rad/s", "hip angular velocity"},
        {"dtheta2", "rad/s", "knee angular velocity"},
        {"theta_m", "rad",
         "atan2(x_com - x, y_com - z): the angle of the line from the sole centre to the centre "
         "of mass from vertical, 0 = the centre of mass straight above the foot's centre"},
        {"Y", "m", "head tip height above the floor (L when standing straight on the foot)"},
        {"L", "m", "total length l1 + l2 + l3"},
        {"x_com", "m", "centre of mass, horizontal"},
        {"y_com", "m", "centre of mass height"},
        {"c_foot", "-", "the foot plate touches the floor (1/0, within contact_tol)", 0, 1},
        {"c_shank", "-", "the shank capsule touches the floor (1/0)", 0, 1},
        {"c_thigh", "-", "the thigh touches the floor (1/0)", 0, 1},
        {"c_trunk", "-", "the trunk or head touches the floor (1/0)", 0, 1},
    };
    i.params = schema().describe();
    i.default_integrator = "discrete";
    i.default_substeps = 1;
    i.default_dt = 0.01;  // brief's suggestion: the 10 ms control period
    i.discrete = true;
    return i;
  }();
  return info;
}

}  // namespace rlx
