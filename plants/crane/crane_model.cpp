#include "plants/crane/crane_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rlx::crane {
namespace {

constexpr double kPi = std::numbers::pi;

using Vec = Eigen::Vector3d;

std::string v3(const Vec& v) { return fmt::format("{:.17g} {:.17g} {:.17g}", v.x(), v.y(), v.z()); }

// (w, x, y, z) as MuJoCo writes a quaternion.
std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return fmt::format("{:.17g} {:.17g} {:.17g} {:.17g}", q.w(), q.x(), q.y(), q.z());
}

// Collision groups (contype / conaffinity bits): 1 world (ground, supports), 2 log, 4 crane.
// The crane never collides with itself (its parts are one rigid mechanism with joint stops).
constexpr const char* kWorld = R"(contype="1" conaffinity="6")";
constexpr const char* kLog = R"(contype="2" conaffinity="5")";
constexpr const char* kCrane = R"(contype="4" conaffinity="3")";
constexpr const char* kVisual = R"(contype="0" conaffinity="0")";

// Inertia of a uniform rod of mass m from a to b (radius r) about its centre, as MuJoCo's
// fullinertia "ixx iyy izz ixy ixz iyz": m L^2 / 12 across, m r^2 / 2 along.
std::string rod_inertial(double m, const Vec& a, const Vec& b, double r) {
  const Vec c = 0.5 * (a + b);
  Vec u = b - a;
  const double len = u.norm();
  u = len > 0 ? Vec(u / len) : Vec(0, 0, 1);
  const double across = m * (len * len / 12.0 + r * r / 4.0), along = m * r * r / 2.0;
  const Eigen::Matrix3d i =
      across * (Eigen::Matrix3d::Identity() - u * u.transpose()) + along * u * u.transpose();
  return fmt::format(
      R"(<inertial pos="{}" mass="{:.17g}" fullinertia="{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}"/>)",
      v3(c), m, i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2));
}

std::string capsule(const std::string& name, const Vec& a, const Vec& b, double r,
                    const char* group) {
  return fmt::format(R"(<geom name="{}" type="capsule" fromto="{} {}" size="{:.17g}" {}/>)", name,
                     v3(a), v3(b), r, group);
}

// One body of the DH chain: frame i relative to frame i-1 at joint value 0, and the joint of
// row i about (hinge) or along (slide) z_{i-1}, written in frame i's coordinates. A hinge
// rotating about that line gives Rz(q) * H(0) = H(q) for standard DH (Rz, Tz commute).
struct Link {
  Eigen::Isometry3d h;  // H^i_{i-1} at joint value 0
  Vec parent_origin;    // origin of frame i-1 in frame i
  Vec joint_axis;       // z_{i-1} in frame i
};

Link link(const DhRow& row) {
  Link l;
  l.h = dh(row);
  const Eigen::Matrix3d rt = l.h.linear().transpose();
  l.parent_origin = -rt * l.h.translation();
  l.joint_axis = rt * Vec::UnitZ();
  return l;
}

std::string body_open(const std::string& name, const Link& l) {
  return fmt::format(R"(<body name="{}" pos="{}" quat="{}">)", name, v3(l.h.translation()),
                     quat(l.h.linear()));
}

std::string joint(const std::string& name, const char* type, const Link& l, double lo, double hi,
                  double damping, double armature) {
  std::string range = std::isfinite(lo) && lo > -1e29
                          ? fmt::format(R"( range="{:.17g} {:.17g}")", lo, hi)
                          : std::string();
  return fmt::format(
      R"(<joint name="{}" type="{}" pos="{}" axis="{}"{} damping="{:.17g}" armature="{:.17g}" solreflimit="0.005 1"/>)",
      name, type, v3(l.parent_origin), v3(l.joint_axis), range, damping, armature);
}

}  // namespace

Eigen::Isometry3d dh(const DhRow& r) {
  Eigen::Isometry3d h = Eigen::Isometry3d::Identity();
  h.rotate(Eigen::AngleAxisd(r.theta, Vec::UnitZ()));
  h.translate(Vec(0, 0, r.d));
  h.translate(Vec(r.a, 0, 0));
  h.rotate(Eigen::AngleAxisd(r.alpha, Vec::UnitX()));
  return h;
}

std::array<DhRow, 12> dh_table(const std::array<double, 8>& q) {
  return {{
      {q[0], 2.425, 0.1800, kPi / 2},
      {q[1], 0, 3.4931, 0},
      {q[2], 0, -0.3925, kPi / 2},
      {0, q[3] + 3.157, 0, 0},
      {0, q[3], 0, -kPi / 2},
      {q[4], 0, -0.2130, -kPi / 2},
      {q[5], 0, 0, -kPi / 2},
      {q[6], 0.578, 0, 0},
      {-kPi / 2, 0, 0.3402, kPi / 2},
      {kPi / 2, 0, 0.8566, 0},
      {kPi / 2, 0, 0.3248, kPi / 2},
      {kPi / 2, 0, 0.8566, 0},
  }};
}

std::string mjcf(const CraneParams& p) {
  const auto rows = dh_table({0, 0, 0, 0, 0, 0, 0, 0});
  Link l[12];
  for (int i = 0; i < 12; ++i) l[i] = link(rows[static_cast<std::size_t>(i)]);
  const double a = p.armature;
  // The stops and the servo reference ranges of the arm joints q1-q4: Table 4.1 widened by
  // limit_margin. The jaws' (open and closed are their working end positions) and the passive
  // q5, q6's stay at Table 4.1.
  auto lo = [&p](int k) { return kLower[static_cast<std::size_t>(k)] - p.limit_margin; };
  auto hi = [&p](int k) { return kUpper[static_cast<std::size_t>(k)] + p.limit_margin; };
  std::string x;
  auto add = [&x](const std::string& s) { x += s + "\n"; };

  add(R"(<mujoco model="crane">)");
  add(R"(<compiler angle="radian" autolimits="true" inertiafromgeom="false"/>)");
  add(fmt::format(R"(<option timestep="{:.17g}" integrator="{}" cone="{}"/>)", p.physics_dt,
                  p.implicit ? "implicit" : "Euler", p.elliptic_cone ? "elliptic" : "pyramidal"));
  add(R"(<size nconmax="200" njmax="1200"/>)");
  add(fmt::format(
      R"(<default><geom friction="{:.17g} 0.005 0.0001" solref="{:.17g} 1"/></default>)",
      p.friction, p.contact_timeconst));
  add("<worldbody>");
  // The ground and the supports resist the log's rolling: condim 6 on them (a contact's condim
  // and each friction coefficient are the larger of its two geoms', so only contacts with the
  // world get it) and the rolling coefficient on the log, rolling_resistance x d/2, set per
  // diameter in plants/crane/crane.cpp. rolling_resistance = 0 keeps MuJoCo's default condim 3
  // (sliding friction only, the model before issue 29).
  const std::string world_friction =
      p.rolling_resistance > 0 ? fmt::format(R"(condim="6" friction="{:.17g} 0.005 0")", p.friction)
                               : std::string();
  add(fmt::format(R"(<geom name="ground" type="plane" size="0 0 1" {} {}/>)", world_friction,
                  kWorld));
  add(fmt::format(R"(<body name="f0" pos="0 0 {:.17g}">)", p.base_height));

  // servo_damping_in_joint: the servo's velocity term kv dq as the joint's damping, which
  // MuJoCo's Euler integrator treats implicitly (an explicit kv of 1e6 on the boom is stable
  // only below about 3 ms), instead of the actuator's bias, which is explicit.
  const auto jd = [&p](double kv) { return p.servo_damping_in_joint ? kv : 0.0; };
  // Frame 1: slewing column (its collision would only touch the fixed base).
  add(body_open("f1", l[0]));
  add(joint("q1", "hinge", l[0], lo(0), hi(0), jd(p.kv_slew), a));
  add(rod_inertial(p.m_column, l[0].parent_origin, Vec::Zero(), 0.25));
  add(capsule("column", l[0].parent_origin, Vec::Zero(), 0.2, kVisual));
  // Frame 2: boom.
  add(body_open("f2", l[1]));
  add(joint("q2", "hinge", l[1], lo(1), hi(1), jd(p.kv_boom), a));
  add(rod_inertial(p.m_boom, l[1].parent_origin, Vec::Zero(), 0.15));
  add(capsule("boom", l[1].parent_origin, Vec::Zero(), 0.15, kCrane));
  // Frame 3: arm (the knuckle of the second boom).
  add(body_open("f3", l[2]));
  add(joint("q3", "hinge", l[2], lo(2), hi(2), jd(p.kv_arm), a));
  add(rod_inertial(p.m_arm, l[2].parent_origin, Vec::Zero(), 0.15));
  add(capsule("arm", l[2].parent_origin, Vec::Zero(), 0.15, kCrane));
  // Frames 4 and 5: the two telescope stages, each extended by q4 (rows 4 and 5).
  add(body_open("f4", l[3]));
  add(joint("q4", "slide", l[3], lo(3), hi(3), jd(p.kv_tele), a));
  add(rod_inertial(p.m_tele, l[3].parent_origin, Vec::Zero(), 0.12));
  add(capsule("tele1", l[3].parent_origin, Vec::Zero(), 0.12, kCrane));
  add(body_open("f5", l[4]));
  add(joint("q4b", "slide", l[4], lo(3), hi(3), 0, a));
  {
    const Vec back = l[4].parent_origin - 1.5 * l[4].joint_axis;
    add(rod_inertial(p.m_tele, back, Vec::Zero(), 0.09));
    add(capsule("tele2", back, Vec::Zero(), 0.09, kCrane));
  }
  // Frames 6 and 7: the passive tip (q5) and tilt (q6) joints.
  add(body_open("f6", l[5]));
  add(joint("q5", "hinge", l[5], kLower[4], kUpper[4], p.damping_tip, a));
  add(rod_inertial(0.5 * p.m_link, l[5].parent_origin, Vec::Zero(), 0.06));
  add(capsule("tip", l[5].parent_origin, Vec::Zero(), 0.06, kCrane));
  add(body_open("f7", l[6]));
  add(joint("q6", "hinge", l[6], kLower[5], kUpper[5], p.damping_tilt, a));
  add(R"(<inertial pos="0 0 0" mass="2" diaginertia="0.02 0.02 0.02"/>)");
  // Frame 8: rotator (q7) carrying the grapple body and its upper plate; z8 points down the
  // hanging grapple, the jaws open along y8, a grasped log lies along x8.
  add(body_open("f8", l[7]));
  add(joint("q7", "hinge", l[7], kLower[6], kUpper[6], jd(p.kv_rot), a));
  add(rod_inertial(0.5 * p.m_link, l[7].parent_origin, Vec::Zero(), 0.06));
  add(capsule("link8", l[7].parent_origin, Vec::Zero(), 0.06, kCrane));
  add(fmt::format(
      R"(<body name="grapple"><inertial pos="0 0 0.06" mass="{:.17g}" diaginertia="{:.17g} {:.17g} {:.17g}"/>)",
      p.m_grapple, p.m_grapple * 0.06, p.m_grapple * 0.06, p.m_grapple * 0.05));
  add(fmt::format(R"(<geom name="plate" type="box" pos="0 0 {:.17g}" size="0.3 0.25 0.03" {}/>)",
                  p.plate_depth - 0.03, kCrane));
  add("</body>");
  // Jaws: frames 9/10 (jaw 1) and 11/12 (jaw 2) branch off frame 8 (eq. 4.3). Each jaw hinge
  // turns about z9 / z11 by jaw_ratio (q8 - 1); positive closes both. Tines are offset along
  // the hinge axis (the log's direction), interleaved so closed jaws pass each other.
  const double jlo = p.jaw_ratio * (kLower[7] - 1.0), jhi = p.jaw_ratio * (kUpper[7] - 1.0);
  auto jaw = [&](int k, const Link& fixed, const Link& hinge, const char* fixed_name,
                 const char* body_name, const char* joint_name, double w1, double w2) {
    add(body_open(fixed_name, fixed));
    add(body_open(body_name, hinge));
    // Jaw 1 carries the servo; jaw 2 follows it through the equality constraint.
    add(joint(joint_name, "hinge", hinge, jlo, jhi, k == 1 ? jd(p.kv_jaw) : 0.0, 0.1 * a));
    add(rod_inertial(p.m_jaw, hinge.parent_origin, Vec::Zero(), 0.1));
    // A curved tong: out to a knee bulging 0.2 m outward (-y of the jaw frame) at half
    // length, back in to the tip (frame 10 / 12) and a short hook inward (+y), so a closed
    // jaw meets a log below its equator and presses it up against the upper plate.
    const Vec knee = 0.5 * hinge.parent_origin + Vec(0, -0.2, 0);
    const Vec hook(-0.06, 0.16, 0.0);
    int n = 0;
    for (double w : {w1, w2}) {
      const Vec off(0, 0, w);
      add(capsule(fmt::format("jaw{}_upper{}", k, n), hinge.parent_origin + off, knee + off,
                  p.jaw_radius, kCrane));
      add(capsule(fmt::format("jaw{}_lower{}", k, n), knee + off, off, p.jaw_radius, kCrane));
      add(capsule(fmt::format("jaw{}_hook{}", k, n), off, off + hook, p.jaw_radius, kCrane));
      ++n;
    }
    add("</body></body>");
  };
  jaw(1, l[8], l[9], "f9", "f10", "jaw1", 0.28, -0.28);
  jaw(2, l[10], l[11], "f11", "f12", "jaw2", 0.12, -0.12);
  add("</body></body></body></body></body></body></body></body>");  // f8 .. f1
  add("</body>");                                                   // f0

  // The log: a free body lying along its local y axis. A capsule of the log's radius and
  // overall length (rounded ends: analytic, fast collisions); mass and inertia are a solid
  // cylinder's, set per episode in plants/crane/crane.cpp. margin = gap = contact_tol: parts within
  // that distance are reported as touching but exert no force until they penetrate.
  {
    const double r = 0.5 * p.log_diameter, h = 0.5 * p.log_length - r;
    add(R"(<body name="log" pos="0 6 1"><freejoint name="log"/>)");
    add(R"(<inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>)");
    add(fmt::format(
        R"(<geom name="log" type="capsule" fromto="0 {:.17g} 0 0 {:.17g} 0" size="{:.17g}" margin="{:.17g}" gap="{:.17g}" {}/>)",
        -h, h, r, p.contact_tol, p.contact_tol, kLog));
    add("</body>");
  }
  // Two support bars across the log (mocap: placed per episode from the initial log pose).
  if (p.supports)
    for (int k = 1; k <= 2; ++k)
      add(fmt::format(
          R"(<body name="support{}" mocap="true" pos="0 0 0"><geom name="support{}" type="box" size="0.5 0.06 0.1" {} {}/></body>)",
          k, k, world_friction, kWorld));
  add("</worldbody>");
  add("<equality>");
  add(R"(<joint joint1="q4b" joint2="q4" polycoef="0 1 0 0 0" solref="0.01 1"/>)");
  add(R"(<joint joint1="jaw2" joint2="jaw1" polycoef="0 1 0 0 0" solref="0.01 1"/>)");
  add("</equality>");
  add("<actuator>");
  auto servo = [&](const char* name, const char* j, double kp, double kv, double f, double lo,
                   double hi) {
    const std::string act =
        lo > -1e29 ? fmt::format(R"( actlimited="true" actrange="{:.17g} {:.17g}")", lo, hi)
                   : std::string();
    add(fmt::format(
        R"(<general name="{}" joint="{}" dyntype="integrator" gainprm="{:.17g}" biastype="affine" biasprm="0 {:.17g} {:.17g}" forcelimited="true" forcerange="{:.17g} {:.17g}"{}/>)",
        name, j, kp, -kp, p.servo_damping_in_joint ? 0.0 : -kv, -f, f, act));
  };
  servo("u1", "q1", p.kp_slew, p.kv_slew, p.f_slew, lo(0), hi(0));
  servo("u2", "q2", p.kp_boom, p.kv_boom, p.f_boom, lo(1), hi(1));
  servo("u3", "q3", p.kp_arm, p.kv_arm, p.f_arm, lo(2), hi(2));
  servo("u4", "q4", p.kp_tele, p.kv_tele, p.f_tele, lo(3), hi(3));
  servo("u7", "q7", p.kp_rot, p.kv_rot, p.f_rot, kLower[6], kUpper[6]);
  servo("u8", "jaw1", p.kp_jaw, p.kv_jaw, p.f_jaw, jlo, jhi);
  add("</actuator>");
  add("</mujoco>");
  return x;
}

bool solve_start(double radius, double tip_z, std::array<double, 8>& q) {
  // The residuals at (q2, q3, q5): wrist radius, lowest jaw tip height, z8's horizontal
  // component along the wrist's radial direction (zero when the grapple hangs).
  auto residual = [&](const Eigen::Vector3d& v) {
    std::array<double, 8> qq = q;
    qq[1] = v[0];
    qq[2] = v[1];
    qq[4] = v[2];
    const auto rows = dh_table(qq);
    Eigen::Isometry3d h = Eigen::Isometry3d::Identity();
    for (std::size_t i = 0; i < 8; ++i) h = h * dh(rows[i]);
    const Eigen::Isometry3d tip1 = h * dh(rows[8]) * dh(rows[9]);
    const Eigen::Isometry3d tip2 = h * dh(rows[10]) * dh(rows[11]);
    const Vec w = h.translation();
    const double rw = std::hypot(w.x(), w.y());
    const Vec er = rw > 0 ? Vec(w.x() / rw, w.y() / rw, 0.0) : Vec(0, 1, 0);
    return Eigen::Vector3d(rw - radius,
                           std::min(tip1.translation().z(), tip2.translation().z()) - tip_z,
                           h.linear().col(2).dot(er));
  };
  // From Table 4.4's q2, q3, q5 (whatever q holds), so the solve always takes that branch.
  Eigen::Vector3d v(0.31, 0.79, 0.47);
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector3d f = residual(v);
    if (f.cwiseAbs().maxCoeff() < 1e-10) {
      if (v[0] < kLower[1] || v[0] > kUpper[1] || v[1] < kLower[2] || v[1] > kUpper[2] ||
          v[2] < kLower[4] || v[2] > kUpper[4])
        return false;
      q[1] = v[0];
      q[2] = v[1];
      q[4] = v[2];
      return true;
    }
    Eigen::Matrix3d j;
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[c] = 1e-6;
      j.col(c) = (residual(v + e) - residual(v - e)) / 2e-6;
    }
    Eigen::Vector3d step = j.fullPivLu().solve(f);
    // Damped: at most 0.3 rad per iteration, so the solve stays on the branch it started on.
    const double big = step.cwiseAbs().maxCoeff();
    if (big > 0.3) step *= 0.3 / big;
    v -= step;
    if (!v.allFinite()) return false;
  }
  return false;
}

}  // namespace rlx::crane
