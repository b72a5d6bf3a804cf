#pragma once
// Any MuJoCo model file as a plant (`plant: {type: mujoco, model: FILE.xml, bodies: [...]}`):
// a discrete map x_next = F(x, u, dt) that steps MuJoCo round(dt / timestep) times, the
// model's <option timestep> shortened so that exactly that many steps fill the control period.
//
// The state vector is the simulator state, as for the crane (plants/crane/crane.hpp): qpos and qvel
// named after the model's joints (a hinge or slide joint `j`: j and dj; a ball joint:
// j_qw..j_qz and dj_wx..dj_wz; a free joint: j_x, j_y, j_z, j_qw..j_qz and dj_vx..dj_wz), the
// actuators' activations (act_<actuator>), MuJoCo's solver warm start (warm_<velocity>) and,
// only when a sensor needs the acceleration stage, the last applied controls
// (<actuator>_ctrl, so such sensors are a function of the state). The mjData the plant steps
// in is a PlantWorkspace the caller owns, rewritten from x on every call, so checkpoints,
// --resume and --env-threads need nothing else.
//
// Inputs are the actuators' controls (ctrlrange as bounds when ctrllimited). Outputs are the
// model's sensors by name (a sensor of dimension > 1: name_0, name_1, ...) and the world
// positions of the bodies asked for (body_x, body_y, body_z), evaluated by mj_forward at x.
#include <memory>
#include <string>
#include <vector>

#include "core/sim/plant.hpp"

struct mjModel_;

namespace rlx {

struct MujocoPlantSpec {
  std::string model;                // the MJCF file (the scenario reader makes it absolute)
  std::vector<std::string> bodies;  // bodies whose world position is an output
  bool operator==(const MujocoPlantSpec&) const = default;
};

class MujocoPlant final : public Plant {
 public:
  static constexpr const char* kType = "mujoco";

  // Loads the model. Throws ConfigError("plant.model", MuJoCo's own message with the file)
  // when MuJoCo rejects it or two of its quantities get the same name, and
  // ConfigError("plant.bodies[i]", ...) for a body the model does not have.
  explicit MujocoPlant(const MujocoPlantSpec& spec);
  ~MujocoPlant() override;

  const PlantInfo& info() const override { return info_; }
  void rhs(double t, const double* x, const double* u, double* dxdt) const override;
  void discrete_step(const double* x, const double* u, double dt, double* x_next) const override;
  std::unique_ptr<PlantWorkspace> make_workspace() const override;
  void discrete_step_with(PlantWorkspace* ws, const double* x, const double* u, double dt,
                          double* x_next) const override;
  void outputs(PlantWorkspace* ws, const double* x, double* y) const override;
  // A ball or free joint whose quaternion was left at zero starts at the model's qpos0 (a free
  // joint whose position and quaternion are all zero: at its pose in the model).
  void complete_state(double* x) const override;
  OptionValues param_values() const override { return {}; }

  const MujocoPlantSpec& spec() const { return spec_; }
  // The model's physics step (<option timestep>) [s].
  double physics_dt() const;

 private:
  struct Workspace;
  Workspace& workspace(PlantWorkspace* ws, std::unique_ptr<PlantWorkspace>& tmp) const;
  void load(Workspace& w, const double* x) const;

  MujocoPlantSpec spec_;
  PlantInfo info_;
  mjModel_* model_ = nullptr;
  int nq_ = 0, nv_ = 0, na_ = 0, nu_ = 0;
  bool ctrl_in_state_ = false;  // some sensor needs the acceleration stage
  int sensor_values_ = 0;       // nsensordata
  std::vector<int> bodies_;     // body ids of spec_.bodies
  std::vector<double> u_lo_, u_hi_;
  struct Quat {
    int qadr;
    bool free;
  };
  std::vector<Quat> quats_;  // ball and free joints
};

}  // namespace rlx
