#pragma once
// The forestry crane of seed 001 chapter 4 as data: the DH table (Table 4.2), the joint ranges
// (Table 4.1), the parameters the thesis leaves open, and the MJCF text generated from them.
// No MuJoCo here: this file only writes XML (plants/crane/crane.cpp loads it).
#include <Eigen/Geometry>
#include <array>
#include <string>

namespace rlx {

// Every quantity the thesis does not give, with its default; the reasons are in the schema
// docs (plants/crane/crane_info.cpp) and docs/plants.md.
struct CraneParams {
  double base_height = 1.5;  // F0 above the ground [m]
  // Table 4.4: q1 = pi/2 - l_theta + rand(); true: the episode's q1 is that offset rand().
  bool q1_from_log = true;
  // Ours, not the thesis's (docs/plants.md): true: complete_state solves q2, q3 and the
  // hanging q5 so the wrist is over the log's centre (radius l_r0) with the lowest jaw tine
  // start_clearance above the log's top (q1, q4, q6, q7, q8 as Table 4.4).
  bool start_over_log = true;
  double start_clearance = 0.1;  // [m]
  // Ours: MuJoCo's joint stops and the servo reference ranges of the arm joints q1-q4 lie
  // limit_margin beyond Table 4.1 (rad or m), so they can be driven past their range and the
  // scenarios' joint-limit termination (range + 0.01) can fire. The jaws keep [0, 3].
  double limit_margin = 0.05;
  // MuJoCo time step [s]: 8 steps per 0.05 s control period (issue 29: with the servo damping
  // in the joints, the largest step whose scripted-grasp outcomes match the 2 ms step's of the
  // model before, docs/plants.md; 0.002 before, then 0.0025).
  double physics_dt = 0.00625;
  bool implicit = false;  // MuJoCo integrator: implicit (true) or Euler (docs/plants.md)
  // Ours: the servos' velocity term kv dq acts as joint damping (implicit in MuJoCo's Euler
  // step) instead of inside the force-limited actuator (explicit); docs/plants.md.
  bool servo_damping_in_joint = true;
  // Ours: MuJoCo's elliptic friction cones (true) or pyramidal ones (false, before issue 29).
  bool elliptic_cone = false;
  // Speed set-point ranges (the input bounds) [rad/s or m/s].
  double u1_max = 0.3, u2_max = 0.3, u3_max = 0.3, u4_max = 0.3, u7_max = 1.0, u8_max = 1.0;
  // Velocity servos: the reference q_ref integrates the set point (q_ref' = u, kept inside the
  // joint range) and the motor tracks it, force = kp (q_ref - q) - kv dq within +-f: a
  // velocity-controlled motor that holds its position at u = 0 (as a velocity constraint
  // does), with gains kp [N m/rad, N/m], kv [N m s/rad, N s/m] and limits f [N m, N].
  double kp_slew = 1e7, kp_boom = 1e7, kp_arm = 5e6, kp_tele = 1e6, kp_rot = 2e4, kp_jaw = 2e4;
  double kv_slew = 1e6, kv_boom = 1e6, kv_arm = 3e5, kv_tele = 4e4, kv_rot = 1.5e3, kv_jaw = 1e3;
  double f_slew = 1e5, f_boom = 2.5e5, f_arm = 1.5e5, f_tele = 5e4, f_rot = 5e3, f_jaw = 2e4;
  // Link masses [kg].
  double m_column = 400, m_boom = 300, m_arm = 150, m_tele = 80, m_link = 20, m_grapple = 120,
         m_jaw = 35;
  double armature = 1.0;       // rotor inertia added to every crane joint [kg m^2 or kg]
  double damping_tip = 200;    // passive q5 [N m s/rad]
  double damping_tilt = 200;   // passive q6 [N m s/rad]
  double jaw_ratio = 0.5;      // jaw rotation per unit of q8 [rad/rad]; q8 = 1: jaws as Table 4.2
  double jaw_radius = 0.04;    // radius of the jaw tines [m]
  double plate_depth = 0.125;  // underside of the upper plate below the wrist (frame 8) [m]
  // The log (Table 4.3 gives length and diameter range).
  double log_length = 4.0;       // [m]
  double log_diameter = 0.5;     // used when the episode sets no d [m]
  double log_density = 600;      // [kg/m^3]
  bool supports = true;          // false: the log lies on the ground (evaluation variant)
  double support_height = 0.2;   // top of the support bars above the ground [m]
  double support_spacing = 2.4;  // distance between the two bars along the log [m]
  // Contact.
  double friction = 0.8;  // sliding friction, grapple / log / supports / ground
  // Ours: rolling resistance coefficient of the log on the ground and the supports (MuJoCo
  // condim-6 rolling friction: a torque up to rolling_resistance x (d/2) x normal force
  // opposes rolling) [-].
  double rolling_resistance = 0.25;
  double contact_timeconst = 0.02;  // MuJoCo solref time constant [s]
  double contact_tol = 0.005;       // distance under which a part counts as touching the log [m]
};

namespace crane {

// One row of Table 4.2: H = Rz(theta) Tz(d) Tx(a) Rx(alpha).
struct DhRow {
  double theta, d, a, alpha;
};

// The standard DH transform of one row.
Eigen::Isometry3d dh(const DhRow& r);

// Table 4.2 evaluated at the joints q = [q1..q8] (q8 unused: the table is the jaw configuration
// q8 = 1, see docs/plants.md), rows 1..12 (index 0 = row 1).
std::array<DhRow, 12> dh_table(const std::array<double, 8>& q);

// Table 4.1.
inline constexpr std::array<double, 8> kLower = {-3.71, -1.2, -0.91, 0.0, -1.57, -0.79, -1e30, 0.0};
inline constexpr std::array<double, 8> kUpper = {3.71, 1.56, 4.6, 4.47, 1.57, 2.36, 1e30, 3.0};

// The MJCF of the crane (fixed base F0 at base_height above the ground plane), the log (a free
// body) and, with supports, two mocap support bars; the log's size is the default diameter
// (plants/crane/crane.cpp resizes it per episode).
std::string mjcf(const CraneParams& p);

// The start over the log (CraneParams::start_over_log): q2, q3 and q5 of q (the others kept) so
// that, by Table 4.2, frame 8 is at horizontal distance `radius` from F0's axis, the lowest jaw
// tip (frames 10, 12 at the jaw pose q8 = 1, the lowest) is at height `tip_z` in F0 and z8 hangs
// vertically. Newton's method from Table 4.4's values; false if it does not converge or leaves
// Table 4.1's ranges (q is then unchanged).
bool solve_start(double radius, double tip_z, std::array<double, 8>& q);

}  // namespace crane
}  // namespace rlx
