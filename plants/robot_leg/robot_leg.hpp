#pragma once
// Morimoto and Doya's three-link, two-joint stand-up robot (lecture 000, slides 8-13; brief
// robot_leg_000.md sections 2, 3 and 8), simulated with MuJoCo: a discrete map
// x_next = F(x, u, dt) over the full simulator state, the crane's pattern (plants/crane/crane.hpp).
//
// Planar in the x-z plane; link 1 = shank with a rigid flat foot, knee (theta2), link 2 =
// thigh, hip (theta1), link 3 = trunk + head. Signs (plants/robot_leg/robot_leg_model.hpp,
// docs/plants.md): every angle is a rotation about +y, positive turning a link's upper end towards
// +x (the robot's back; it faces -x); upright is phi = theta1 = theta2 = 0, lying on the back is
// phi = +pi/2 with theta1 = theta2 = 0.
//
// State (MuJoCo's qpos order, then qvel, then the warm start, then two monitors):
//   x, z, phi, knee, hip            the sole centre's position [m], link 1's angle from
//                                   vertical, the knee (theta2) and hip (theta1) angles [rad]
//   dx, dz, dphi, dknee, dhip       their velocities
//   warm0..warm4                    MuJoCo's qacc_warmstart (a resumed run continues bit for bit)
//   t_up                            time the head has been continuously at Y >= upright_height L
//   y_peak                          the highest head height Y of the episode so far
// With hip_locked there is no hip joint: no hip, dhip, warm4 (14 states) and no input tau1.
// The joint states are not named theta1, theta2: those are outputs (the env's variable table
// holds one name once), as are theta0 = phi and their velocities.
// Inputs: tau1 (hip) then tau2 (knee) [N m], clipped to +-tau1_max, +-tau2_max.
#include <memory>
#include <string>

#include "core/sim/plant.hpp"
#include "plants/robot_leg/robot_leg_model.hpp"

struct mjModel_;

namespace rlx {

class RobotLeg final : public Plant {
 public:
  // Indices into the outputs.
  enum Output : int {
    kTheta0 = 0,  // pitch = phi
    kTheta1,      // hip (0 with hip_locked)
    kTheta2,      // knee
    kDtheta0,
    kDtheta1,
    kDtheta2,
    kThetaM,  // atan2(x_g - x_foot, y_g - y_foot), 0 = centre of mass straight above the sole
              // centre
    kY,       // head tip height
    kL,       // l1 + l2 + l3
    kXCom,
    kYCom,
    kCFoot,
    kCShank,
    kCThigh,
    kCTrunk,
    kNumOutputs
  };
  // Where each quantity sits in this instance's state vector (hip, dhip = -1 with hip_locked).
  struct Layout {
    int x = 0, z = 1, phi = 2, knee = 3, hip = 4;
    int dx = 5, dz = 6, dphi = 7, dknee = 8, dhip = 9;
    int warm = 10;  // nv entries
    int t_up = 15, y_peak = 16;
    int nq = 5, nv = 5, n = 17;
  };
  // The candidate floor contact features at a state, in the world's x-z plane: circles (the
  // capsules' end caps, radius link_radius) and points (the foot plate's four corners, radius
  // 0), whose lowest points z - radius are where the robot can touch the floor; and the centre
  // of mass. Order: foot corners, then the lower and upper cap of shank, thigh, trunk.
  struct Geometry {
    static constexpr int kFeatures = 10;
    double cx[kFeatures], cz[kFeatures], radius[kFeatures];
    double x_com = 0, y_com = 0;
  };
  // The robot resting on (or above) the floor: the lowest point of its collision geometry, the
  // horizontal extent [x_lo, x_hi] of the features' lowest points within `tol` of it (the
  // support of the floor contacts when the lowest point is on the floor), the centre of mass.
  struct Support {
    double z_min = 0, x_lo = 0, x_hi = 0, x_com = 0, y_com = 0;
  };
  static Support support_of(const Geometry& g, double tol);

  static const PlantInfo& static_info();
  static const Schema<RobotLegParams>& schema();
  static std::unique_ptr<Plant> make(const OptionValues& values);

  // Generates the MJCF from the parameters and loads it; throws ConfigError("plant.params...")
  // for inconsistent parameters.
  explicit RobotLeg(const RobotLegParams& p = {});
  ~RobotLeg() override;
  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  void discrete_step(const double* x, const double* u, double dt, double* x_next) const override;
  std::unique_ptr<PlantWorkspace> make_workspace() const override;
  void discrete_step_with(PlantWorkspace* ws, const double* x, const double* u, double dt,
                          double* x_next) const override;
  void outputs(PlantWorkspace* ws, const double* x, double* y) const override;
  // Puts the robot on the floor: z such that the lowest point of its collision geometry is at
  // z = 0 (no penetration, no drop; x, phi, the joints and the velocities as sampled), the warm
  // start 0, and y_peak at least the initial head height.
  void complete_state(double* x) const override;
  OptionValues param_values() const override { return schema().write(p_); }

  const RobotLegParams& params() const { return p_; }
  const Layout& layout() const { return lay_; }
  // With the caller's workspace (nullptr: a temporary one).
  Geometry geometry(PlantWorkspace* ws, const double* x) const;
  Support support(PlantWorkspace* ws, const double* x, double tol) const {
    return support_of(geometry(ws, x), tol);
  }
  // The MJCF this instance loaded.
  const std::string& mjcf() const { return mjcf_; }

 private:
  struct Workspace;
  Workspace& workspace(PlantWorkspace* ws, std::unique_ptr<PlantWorkspace>& tmp) const;
  void load(Workspace& w, const double* x) const;
  Geometry geometry_at(const Workspace& w) const;

  RobotLegParams p_;
  PlantInfo info_;
  Layout lay_;
  std::string mjcf_;
  mjModel_* model_ = nullptr;
  int geom_[4] = {-1, -1, -1, -1};  // foot, shank, thigh, trunk
  int head_site_ = -1;
};

}  // namespace rlx
