// What the crane plant is, for its users and `rlx list plants crane`: every parameter with its
// unit, range and where its value comes from (the thesis or ours), and the states, inputs and
// outputs with their units and bounds. The simulation is plants/crane/crane.cpp.
#include <numbers>
#include <string>

#include "plants/crane/crane.hpp"

namespace rlx {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

const Schema<CraneParams>& Crane::schema() {
  using P = CraneParams;
  static const Schema<P> s =
      Schema<P>("plant crane")
          .number("base_height", &P::base_height, "m",
                  "height of F0 above the ground (not in the thesis; 1.5 puts the jaw tips of "
                  "the Table 4.4 pose 1.33 m up, above the largest log on its supports)",
                  0.0, 10.0)
          .boolean("q1_from_log", &P::q1_from_log,
                   "true: the initial q1 (env.init.q1) is the offset rand() of Table 4.4 and the "
                   "crane starts at q1 = pi/2 - l_theta0 + q1, over the log; false: q1 as given")
          .boolean("start_over_log", &P::start_over_log,
                   "ours, not the thesis's: true: the episode starts with the wrist over the "
                   "log's centre (radius l_r0) and the lowest jaw tine start_clearance above the "
                   "log's top, q2, q3 and the hanging q5 solved from Table 4.2 (env.init's q2, q3, "
                   "q5 are then replaced; q1, q4, q6, q7, q8 as given); false: Table 4.4's joints "
                   "as given (the grapple 1.1-1.4 m above the target point)")
          .number("start_clearance", &P::start_clearance, "m",
                  "ours: gap between the lowest jaw tine (jaws at q8 = 1, hanging) and the log's "
                  "top at the start (start_over_log)",
                  0.0, 2.0)
          .number("limit_margin", &P::limit_margin, "rad or m",
                  "ours: MuJoCo's joint stops and the servo reference ranges of q1-q4 lie this "
                  "far beyond Table 4.1, so the arm can be driven past its range and the "
                  "scenarios' termination at range + 0.01 fires; 0: the references stop at the "
                  "range and the termination (almost) never fires. The jaws (open and closed are "
                  "their working ends) and the passive q5, q6 keep Table 4.1's stops",
                  0.0, 0.5)
          .number("physics_dt", &P::physics_dt, "s",
                  "MuJoCo time step (not in the thesis); the control period is split into "
                  "round(dt / physics_dt) steps. Default 0.00625 with servo_damping_in_joint: the "
                  "scripted grasp's outcomes match those of the 2 ms step with the damping in "
                  "the actuators (the model before issue 29) in 89 of 90 episodes (8.3 ms: 85, "
                  "10 ms: 84; docs/plants.md)",
                  1e-5, 0.05)
          .boolean("implicit", &P::implicit,
                   "false (default): MuJoCo's semi-implicit Euler, stable with these servos at "
                   "the 2 ms step and half the cost; true: MuJoCo 2.2's implicit integrator, "
                   "which differentiates every velocity-dependent force including Coriolis "
                   "(docs/plants.md; crane figures before 2026-12-23 used it)")
          .boolean("servo_damping_in_joint", &P::servo_damping_in_joint,
                   "true (default): each servo's velocity term kv dq is the joint's damping, which "
                   "MuJoCo's "
                   "Euler step integrates implicitly, so the step may exceed the ~3 ms at which "
                   "the explicit kv of the boom servo oscillates; it then also acts while the "
                   "motor is at its force limit (ours, docs/plants.md)")
          .boolean("elliptic_cone", &P::elliptic_cone,
                   "true: MuJoCo's elliptic friction cones (fewer constraint rows with the "
                   "condim-6 rolling contacts); false: pyramidal cones, as before issue 29")
          .number("u1_max", &P::u1_max, "rad/s",
                  "slewing speed set-point range +-u1_max (not in the thesis)", 1e-6, 10)
          .number("u2_max", &P::u2_max, "rad/s", "boom speed set-point range", 1e-6, 10)
          .number("u3_max", &P::u3_max, "rad/s", "arm speed set-point range", 1e-6, 10)
          .number("u4_max", &P::u4_max, "m/s", "telescope speed set-point range", 1e-6, 10)
          .number("u7_max", &P::u7_max, "rad/s", "rotator speed set-point range", 1e-6, 20)
          .number("u8_max", &P::u8_max, "1/s", "jaw speed set-point range (q8 units per s)", 1e-6,
                  20)
          .number("kp_slew", &P::kp_slew, "N m/rad",
                  "servo stiffness of q1: force = kp (q_ref - q) - kv dq within +-f, q_ref' = u "
                  "(a velocity-controlled motor that holds still at u = 0; the thesis names "
                  "velocity-controlled motors only)",
                  0.0, 1e10)
          .number("kp_boom", &P::kp_boom, "N m/rad", "servo stiffness of q2", 0.0, 1e10)
          .number("kp_arm", &P::kp_arm, "N m/rad", "servo stiffness of q3", 0.0, 1e10)
          .number("kp_tele", &P::kp_tele, "N/m", "servo stiffness of q4", 0.0, 1e10)
          .number("kp_rot", &P::kp_rot, "N m/rad", "servo stiffness of q7", 0.0, 1e10)
          .number("kp_jaw", &P::kp_jaw, "N m/rad",
                  "servo stiffness of the jaw hinge (with q_ref at the closed stop it squeezes "
                  "the log with up to f_jaw)",
                  0.0, 1e10)
          .number("kv_slew", &P::kv_slew, "N m s/rad", "servo damping of q1 (about critical)", 0.0,
                  1e10)
          .number("kv_boom", &P::kv_boom, "N m s/rad", "servo damping of q2", 0.0, 1e10)
          .number("kv_arm", &P::kv_arm, "N m s/rad", "servo damping of q3", 0.0, 1e10)
          .number("kv_tele", &P::kv_tele, "N s/m", "servo damping of q4", 0.0, 1e10)
          .number("kv_rot", &P::kv_rot, "N m s/rad", "servo damping of q7", 0.0, 1e10)
          .number("kv_jaw", &P::kv_jaw, "N m s/rad", "servo damping of the jaw hinge", 0.0, 1e10)
          .number("f_slew", &P::f_slew, "N m", "torque limit of q1", 0.0, 1e9)
          .number("f_boom", &P::f_boom, "N m",
                  "torque limit of q2 (holds boom, arm and a 0.8 m log at full reach)", 0.0, 1e9)
          .number("f_arm", &P::f_arm, "N m", "torque limit of q3", 0.0, 1e9)
          .number("f_tele", &P::f_tele, "N", "force limit of q4", 0.0, 1e9)
          .number("f_rot", &P::f_rot, "N m", "torque limit of q7", 0.0, 1e9)
          .number("f_jaw", &P::f_jaw, "N m", "torque limit of the jaw hinge (the squeeze)", 0.0,
                  1e9)
          .number("m_column", &P::m_column, "kg",
                  "column mass (the thesis gives only the 1981 kg total with the truck)", 1e-3, 1e5)
          .number("m_boom", &P::m_boom, "kg", "boom (q2 link) mass", 1e-3, 1e5)
          .number("m_arm", &P::m_arm, "kg", "arm (q3 link) mass", 1e-3, 1e5)
          .number("m_tele", &P::m_tele, "kg", "mass of each telescope stage", 1e-3, 1e5)
          .number("m_link", &P::m_link, "kg", "mass of the tip/tilt links (q5, q6)", 1e-3, 1e4)
          .number("m_grapple", &P::m_grapple, "kg", "rotator, grapple body and upper plate", 1e-3,
                  1e4)
          .number("m_jaw", &P::m_jaw, "kg", "mass of each jaw", 1e-3, 1e4)
          .number("armature", &P::armature, "kg m^2",
                  "rotor inertia added to every joint (numerical regularisation; jaws 1/10)", 0.0,
                  1e4)
          .number("damping_tip", &P::damping_tip, "N m s/rad",
                  "damping of the passive tip joint q5 (swinging decays in a few seconds)", 0.0,
                  1e6)
          .number("damping_tilt", &P::damping_tilt, "N m s/rad",
                  "damping of the passive tilt joint q6", 0.0, 1e6)
          .number("jaw_ratio", &P::jaw_ratio, "rad",
                  "jaw rotation per unit q8; q8 = 1 is Table 4.2's straight jaws, q8 = 0 open "
                  "(tips 1.5 m apart), q8 = 3 closed",
                  0.05, 2.0)
          .number("jaw_radius", &P::jaw_radius, "m", "radius of the jaw tines", 0.005, 0.2)
          .number("plate_depth", &P::plate_depth, "m",
                  "underside of the upper plate below the wrist: 0.125 so that policy B's "
                  "g_zoff = 0.125 + d/2 puts the log against it",
                  0.03, 0.8)
          .number("log_length", &P::log_length, "m", "log length (Table 4.3: 4 m)", 0.5, 20)
          .number("log_diameter", &P::log_diameter, "m",
                  "log diameter when the episode does not set the state d", 0.05, 1.0)
          .number("log_density", &P::log_density, "kg/m^3",
                  "wood density (not in the thesis; 600 is a seasoned conifer)", 1.0, 2000)
          .boolean("supports", &P::supports,
                   "true: the log rests on two support bars (training); false: on the ground "
                   "(the evaluation variant of section 4.4.3)")
          .number("support_height", &P::support_height, "m",
                  "top of the support bars (Table 4.3's l_z = 0.2 + d/2)", 0.0, 2.0)
          .number("support_spacing", &P::support_spacing, "m",
                  "distance between the support bars along the log (not in the thesis)", 0.1, 10)
          .number("friction", &P::friction, "-", "sliding friction of every contact", 0.0, 5.0)
          .number("rolling_resistance", &P::rolling_resistance, "-",
                  "ours: rolling resistance coefficient of the log on the ground and the support "
                  "bars (MuJoCo condim-6 rolling friction: a torque up to rolling_resistance x "
                  "d/2 x the normal force opposes rolling, as soil, bark and branch stubs do; "
                  "0.25 stops a log pushed at 1 m/s across its axis within 0.3 m, whatever its "
                  "diameter; 0: sliding friction only, the log rolls on for ever)",
                  0.0, 2.0)
          .number("contact_timeconst", &P::contact_timeconst, "s",
                  "contact softness (MuJoCo solref time constant; at least 2 physics_dt)", 1e-4,
                  1.0)
          .number("contact_tol", &P::contact_tol, "m",
                  "a grapple part within this distance of the log counts as touching (t1-t3)", 0.0,
                  0.1);
  return s;
}

const PlantInfo& Crane::static_info() {
  static const PlantInfo info = [] {
    PlantInfo i;
    i.name = "crane";
    i.summary = "forestry crane grasping a log (001 chapter 4), MuJoCo contact simulation";
    i.equation =
        "001 Tables 4.1-4.4, eqs. (4.1)-(4.6): 8-DoF standard-DH chain of Table 4.2 "
        "(telescope stages coupled on q4, jaws on q8), velocity servos on q1-q4, q7, q8, "
        "passive q5, q6; a free 4 m log on two support bars or the ground";
    i.assumptions =
        "A discrete map: MuJoCo 2.2 steps the control period in round(dt / physics_dt) steps "
        "(integrator 'discrete'). The state is the full simulator state (joints, the log's free "
        "joint, the solver warm start) plus the episode constants d, l_r0, l_theta0, l_phi0; "
        "set them with env.init (Table 4.3/4.4) and complete_state places the log at rest. "
        "Fixed base (F0 welded base_height above the ground, no truck). q8 = 0 is open and 3 "
        "closed (the thesis's prose; Table 4.2 is the jaw pose q8 = 1); each jaw turns "
        "jaw_ratio (q8 - 1). The twins q4b, q8b follow q4, q8 through MuJoCo equality "
        "constraints. The log is a capsule of the log's radius and overall length (rounded "
        "ends, fast analytic contacts) with a solid cylinder's mass and inertia. l_phi = 0 is "
        "the log along +y, across the jaws at g_phi = q1 - q7 = 0; l_theta is measured from "
        "+y (log at (l_r sin l_theta, l_r cos l_theta)). World frame: F0's axes, z from the "
        "ground. Masses, gains, limits, damping, friction and steps are not in the thesis: "
        "see the parameters and docs/plants.md.";
    const char* qnames[8] = {"q1", "q2", "q3", "q4", "q5", "q6", "q7", "q8"};
    const char* qdocs[8] = {"slewing joint",
                            "boom joint",
                            "arm joint",
                            "telescopic extension",
                            "tip joint (passive)",
                            "tilt joint (passive)",
                            "rotator",
                            "grapple jaws (0 open, 3 closed)"};
    for (int k = 0; k < 8; ++k)
      i.states.push_back({qnames[k], k == 3 ? "m" : "rad", qdocs[k],
                          k == 6 ? -kInf : crane::kLower[static_cast<std::size_t>(k)],
                          k == 6 ? kInf : crane::kUpper[static_cast<std::size_t>(k)]});
    i.states.push_back({"q4b", "m", "second telescope stage (follows q4)", 0.0, 4.47});
    i.states.push_back({"q8b", "rad", "second jaw (follows q8)", 0.0, 3.0});
    for (const char* c : {"x", "y", "z"})
      i.states.push_back({std::string("log_") + c, "m", "log centre of mass (world)"});
    for (const char* c : {"qw", "qx", "qy", "qz"})
      i.states.push_back({std::string("log_") + c, "-", "log orientation quaternion"});
    for (int k = 0; k < 8; ++k)
      i.states.push_back({std::string("d") + qnames[k], k == 3 ? "m/s" : "rad/s",
                          std::string("velocity of ") + qnames[k]});
    i.states.push_back({"dq4b", "m/s", "velocity of q4b"});
    i.states.push_back({"dq8b", "rad/s", "velocity of q8b"});
    for (const char* c : {"vx", "vy", "vz"})
      i.states.push_back({std::string("log_") + c, "m/s", "log linear velocity (world)"});
    for (const char* c : {"wx", "wy", "wz"})
      i.states.push_back({std::string("log_") + c, "rad/s", "log angular velocity (log frame)"});
    for (int k = 0; k < 16; ++k)
      i.states.push_back({"warm" + std::to_string(k), "-",
                          "MuJoCo solver warm start (qacc_warmstart), kept so a resumed run "
                          "continues bit for bit"});
    for (const char* r : {"ref1", "ref2", "ref3", "ref4", "ref7", "ref8"})
      i.states.push_back({r, "rad or m", "servo reference q_ref of the joint (MuJoCo act)"});
    i.states.push_back({"d", "m",
                        "log diameter, constant in an episode (0: log_diameter); Table 4.3's range",
                        0.2, 0.8});
    // Table 4.3's initial ranges (start_over_log needs a log within the crane's reach).
    i.states.push_back({"l_r0", "m", "initial log distance from F0 (Table 4.3)", 5.0, 7.0});
    i.states.push_back(
        {"l_theta0", "rad", "initial log polar angle, from +y (Table 4.3)", -0.26, 0.26});
    i.states.push_back({"l_phi0", "rad", "initial log yaw (Table 4.3)", -kPi / 2, kPi / 2});
    i.inputs = {
        {"u1", "rad/s", "slewing speed set point", -0.3, 0.3},
        {"u2", "rad/s", "boom speed set point", -0.3, 0.3},
        {"u3", "rad/s", "arm speed set point", -0.3, 0.3},
        {"u4", "m/s", "telescope speed set point", -0.3, 0.3},
        {"u7", "rad/s", "rotator speed set point", -1.0, 1.0},
        {"u8", "1/s", "jaw speed set point (q8 per s; positive closes)", -1.0, 1.0},
    };
    i.outputs = {
        {"t1", "-", "jaw 1 touches the log (1/0)", 0, 1},
        {"t2", "-", "jaw 2 touches the log (1/0)", 0, 1},
        {"t3", "-", "the upper plate touches the log (1/0)", 0, 1},
        {"g_x", "m", "grapple (wrist, frame 8) position d_g, eq. (4.4), world"},
        {"g_y", "m", "d_g, y"},
        {"g_z", "m", "d_g, z above the ground"},
        {"g_phi", "rad", "grapple yaw q1 - q7, eq. (4.6)"},
        {"l_x", "m", "log centre of mass, x"},
        {"l_y", "m", "log centre of mass, y"},
        {"l_z", "m", "log centre of mass height above the ground (Table 4.3)"},
        {"l_r", "m", "log distance from F0's axis (Table 4.3)"},
        {"l_theta", "rad", "log polar angle from +y (Table 4.3)"},
        {"l_phi", "rad", "log yaw, folded into [-pi/2, pi/2) (Table 4.3)"},
        {"l_z0", "m", "the log's rest height: support_height (with supports) + d/2"},
        {"z_min", "m", "lowest point of any crane collision part or the log (< 0: in the ground)"},
    };
    i.params = schema().describe();
    i.default_integrator = "discrete";
    i.default_substeps = 1;
    i.default_dt = 0.05;  // not in the thesis: 1000 steps = 50 s episodes
    i.discrete = true;
    return i;
  }();
  return info;
}

}  // namespace rlx
