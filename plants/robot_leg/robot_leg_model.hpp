#pragma once
// The three-link, two-joint robot of Morimoto and Doya's stand-up task (lecture 000, slides
// 8-13; brief robot_leg_000.md sections 2, 3 and 8) as data: its parameters and the MJCF text
// generated from them. No MuJoCo here: this file only writes XML (plants/robot_leg/robot_leg.cpp
// loads it). The paper's parameter table was not retrievable; every default is the brief's
// suggestion [S] or ours (each parameter's doc in plants/robot_leg/robot_leg_info.cpp says which).
//
// Geometry and signs (one convention everywhere, docs/plants.md):
// - Planar in the world x-z plane, z up, the floor at z = 0. The robot faces -x: its front
//   (the side the trunk folds towards) is -x, its back +x.
// - Every angle is a rotation about +y, positive when it turns a link's upper end towards +x
//   (backwards): MuJoCo hinges with axis (0, 1, 0). phi is the absolute angle of link 1 (the
//   shank) from vertical; the knee theta2 and the hip theta1 are relative, so the links'
//   absolute angles are phi, phi + theta2 and phi + theta2 + theta1 (brief section 3).
// - Upright: phi = theta1 = theta2 = 0 (all links vertical). Lying on the back: phi = +pi/2,
//   theta1 = theta2 = 0 (head at +x of the foot); lying on the front: phi = -pi/2.
// - Knee flexion is positive (theta2 in [0, 150] deg: the shank folds behind the thigh), hip
//   flexion negative (theta1 in [-150, 30] deg: the trunk folds forward).
// - The root (MuJoCo slide x, slide z, hinge y) is on link 1 at the centre of the sole (the
//   underside of the foot plate): the state's x, z are the sole centre's position, phi turns
//   about it. l1 runs from the sole to the knee, so the foot plate's thickness is inside l1
//   and the straight body standing on its foot has its head tip at height L = l1 + l2 + l3.
#include <string>

namespace rlx {

struct RobotLegParams {
  // Links, foot to head (brief section 2 [S]).
  double l1 = 0.20, l2 = 0.20, l3 = 0.25;  // shank (sole to knee), thigh, trunk + head [m]
  double m1 = 0.5, m2 = 0.5, m3 = 1.0;     // [kg], centre of mass at each link's midpoint
  double foot_length = 0.08;               // flat plate centred under the ankle [m] [S]
  double foot_thickness = 0.01;            // [m] (ours)
  double link_radius = 0.04;               // capsule radius of the three links [m] (ours)
  // Joint ranges [deg] (MuJoCo limited joints) [S].
  double hip_min = -150, hip_max = 30, knee_min = 0, knee_max = 150;
  double tau1_max = 3.0, tau2_max = 3.0;  // hip, knee torque limits [N m] [S]
  double joint_damping = 0.01;            // viscous, hip and knee [N m s/rad] [S]
  double friction = 0.8;                  // sliding friction of the floor contacts [S]
  double physics_dt = 0.001;              // MuJoCo time step [s] [S]
  bool rk4 = false;  // MuJoCo's integrator: semi-implicit Euler (false) or RK4 (ours)
  double contact_timeconst = 0.005;  // floor contact softness, MuJoCo solref [s] (ours)
  double limit_timeconst = 0.002;    // joint-limit softness, MuJoCo solreflimit [s] (ours)
  double contact_tol = 0.001;        // a body within this of the floor touches it [m] (ours)
  double upright_height = 0.9;       // t_up counts while Y >= upright_height L [-] (ours)
  // The one-joint task (brief section 8): the hip welded at theta1 = 0, the knee alone acts.
  bool hip_locked = false;
};

namespace robot_leg {

// The MJCF: a floor plane and the robot (bodies "shank", "thigh", "trunk"; geoms "foot",
// "shank", "thigh", "trunk"; joints "x", "z", "phi", "knee", "hip"; site "head" at the head
// tip; motors "tau1" (hip) then "tau2" (knee)); with hip_locked no joint "hip" and no motor
// "tau1". Only the floor and the robot collide, never two of the robot's parts.
std::string mjcf(const RobotLegParams& p);

}  // namespace robot_leg
}  // namespace rlx
