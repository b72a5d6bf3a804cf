#include "plants/robot_leg/robot_leg_model.hpp"

#include <fmt/format.h>

namespace rlx::robot_leg {
namespace {

// Collision bits (contype / conaffinity): the floor collides with the robot's parts, the parts
// never with each other (the links pass through one another when folded; MuJoCo would also
// exclude the parent-child pairs by itself).
constexpr const char* kFloor = R"(contype="1" conaffinity="2")";
constexpr const char* kBody = R"(contype="2" conaffinity="1")";

// A link of mass m and length l with its centre of mass at its midpoint on the body's z axis:
// a uniform rod's inertia m l^2 / 12 across (the planar one is about y), m r^2 / 2 along.
std::string rod(double m, double l, double r) {
  const double across = m * l * l / 12.0, along = 0.5 * m * r * r;
  return fmt::format(
      R"(<inertial pos="0 0 {:.17g}" mass="{:.17g}" diaginertia="{:.17g} {:.17g} {:.17g}"/>)",
      0.5 * l, m, across, across, along);
}

std::string capsule(const char* name, double z0, double z1, double r) {
  return fmt::format(
      R"(<geom name="{}" type="capsule" fromto="0 0 {:.17g} 0 0 {:.17g}" size="{:.17g}" {}/>)",
      name, z0, z1, r, kBody);
}

std::string hinge(const char* name, double lo_deg, double hi_deg, double damping) {
  return fmt::format(
      R"(<joint name="{}" type="hinge" axis="0 1 0" range="{:.17g} {:.17g}" damping="{:.17g}"/>)",
      name, lo_deg, hi_deg, damping);
}

}  // namespace

std::string mjcf(const RobotLegParams& p) {
  const double r = p.link_radius;
  std::string x;
  auto add = [&x](const std::string& s) { x += s + "\n"; };
  add(R"(<mujoco model="robot_leg">)");
  // Ranges in degrees (the brief's unit); everything else SI.
  add(R"(<compiler angle="degree" autolimits="true" inertiafromgeom="false"/>)");
  add(fmt::format(R"(<option timestep="{:.17g}" integrator="{}"/>)", p.physics_dt,
                  p.rk4 ? "RK4" : "Euler"));
  add(R"(<size nconmax="64" njmax="256"/>)");
  add(fmt::format(
      R"(<default><geom friction="{:.17g} 0.005 0.0001" solref="{:.17g} 1"/><joint solreflimit="{:.17g} 1"/></default>)",
      p.friction, p.contact_timeconst, p.limit_timeconst));
  add("<worldbody>");
  add(fmt::format(R"(<geom name="floor" type="plane" size="0 0 1" {}/>)", kFloor));
  // Link 1, the shank with its foot plate: the root, at the centre of the sole.
  add(R"(<body name="shank" pos="0 0 0">)");
  add(R"(<joint name="x" type="slide" axis="1 0 0"/>)");
  add(R"(<joint name="z" type="slide" axis="0 0 1"/>)");
  add(R"(<joint name="phi" type="hinge" axis="0 1 0"/>)");
  add(rod(p.m1, p.l1, r));
  add(fmt::format(
      R"(<geom name="foot" type="box" pos="0 0 {:.17g}" size="{:.17g} {:.17g} {:.17g}" {}/>)",
      0.5 * p.foot_thickness, 0.5 * p.foot_length, r, 0.5 * p.foot_thickness, kBody));
  // The capsule's lower cap ends on the plate's top face.
  add(capsule("shank", p.foot_thickness + r, p.l1, r));
  // Link 2, the thigh, at the knee.
  add(fmt::format(R"(<body name="thigh" pos="0 0 {:.17g}">)", p.l1));
  add(hinge("knee", p.knee_min, p.knee_max, p.joint_damping));
  add(rod(p.m2, p.l2, r));
  add(capsule("thigh", 0.0, p.l2, r));
  // Link 3, trunk and head, at the hip (welded straight with hip_locked).
  add(fmt::format(R"(<body name="trunk" pos="0 0 {:.17g}">)", p.l2));
  if (!p.hip_locked) add(hinge("hip", p.hip_min, p.hip_max, p.joint_damping));
  add(rod(p.m3, p.l3, r));
  // The upper cap ends at the head tip, l3 above the hip.
  add(capsule("trunk", 0.0, p.l3 - r, r));
  add(fmt::format(R"(<site name="head" pos="0 0 {:.17g}"/>)", p.l3));
  add("</body></body></body>");
  add("</worldbody>");
  add("<actuator>");
  if (!p.hip_locked)
    add(fmt::format(R"(<motor name="tau1" joint="hip" ctrlrange="{:.17g} {:.17g}"/>)", -p.tau1_max,
                    p.tau1_max));
  add(fmt::format(R"(<motor name="tau2" joint="knee" ctrlrange="{:.17g} {:.17g}"/>)", -p.tau2_max,
                  p.tau2_max));
  add("</actuator>");
  add("</mujoco>");
  return x;
}

}  // namespace rlx::robot_leg
